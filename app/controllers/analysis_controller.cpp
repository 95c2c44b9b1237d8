#include "app/controllers/analysis_controller.h"

#include "core/collision/collision_world.h"
#include "core/demos/bvh.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/demos/mapping.h"
#include "core/demos/mapping_report.h"
#include "core/demos/recording.h"
#include "core/demos/task_basis.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/experiments/hand_arm_study.h"
#include "core/scene/scene.h"

#include <QFileInfo>

#include <algorithm>
#include <exception>
#include <fstream>

namespace sinergia::app {
AnalysisController::AnalysisController(QObject* parent) : QObject(parent), m_runner(this)
{
    qRegisterMetaType<std::vector<sinergia::app::BasisSource>>();
    qRegisterMetaType<sinergia::app::GraspAnalysis>();
    connect(&m_runner, &JobRunner::progress, this, &AnalysisController::progress);
}

bool AnalysisController::launch(
    std::function<void(const StopToken&, const JobRunner::Report&, std::vector<BasisSource>&, QStringList&)> work)
{
    struct Made {
        std::vector<BasisSource> bases;
        QStringList errors;
    };
    auto made = std::make_shared<Made>();
    return m_runner.start(
        [work = std::move(work), made](const StopToken& stop, const JobRunner::Report& report) {
            work(stop, report, made->bases, made->errors);
            if (stop.stopRequested()) made->errors << tr("cancelled");
        },
        [this, made] { emit finished(made->bases, made->errors); });
}

bool AnalysisController::computeBases(std::shared_ptr<const scene::Scene> scene, const QStringList& tasks, std::uint32_t seed,
                                      int operators, int executions)
{
    return launch([scene, tasks, seed, operators, executions](const StopToken& stop, const JobRunner::Report& report,
                                                             std::vector<BasisSource>& bases, QStringList& errors) {
        for (int i = 0; i < tasks.size() && !stop.stopRequested(); ++i) {
            report(JobProgress::ofSteps(i, int(tasks.size()), tasks[i]));
            try {
                const scene::TaskDefinition* task = scene->task(tasks[i].toStdString());
                if (!task) throw std::runtime_error("no task '" + tasks[i].toStdString() + "' in the scene");
                demos::DemonstratorOptions options;
                options.seed = seed;
                options.operators = operators;
                options.executions = executions;
                BasisSource source;
                demos::MappingResult mapped;
                source.basis = demos::demonstratedBasis(*scene, *task, options, true, &mapped);
                source.basis.name = task->name;
                source.demonstrations = {{"source", "virtual demonstrator"}, {"task", task->name}, {"seed", seed},
                                         {"operators", operators}, {"executions", executions}, {"mapping", "collision-aware"},
                                         {"mapped", demos::mappingSummaryJson(mapped, 5)}};
                source.summary = QString::fromStdString(task->name + ": " + demos::mappingSummaryText(mapped));
                bases.push_back(std::move(source));
            } catch (const std::exception& e) {
                errors << tasks[i] + ": " + e.what();
            }
        }
    });
}

bool AnalysisController::analyseGrasps(std::shared_ptr<const scene::Scene> scene, const GraspAnalysisOptions& options)
{
    auto analysis = std::make_shared<GraspAnalysis>();
    analysis->scene = scene;
    return m_runner.start(
        [scene, options, analysis](const StopToken& stop, const JobRunner::Report& report) {
            experiments::HandArmStudyOptions study;
            study.robot = options.robot;
            study.object = options.object;
            study.glove.seed = options.seed;
            study.glove.operators = options.operators;
            study.glove.repetitions = options.repetitions;
            study.goalHand = options.goalHand;
            int stage = 0;
            try {
                const experiments::HandArmSetup setup = experiments::prepareHandArm(
                    *scene, study, [&](const std::string& line) { report(JobProgress::ofSteps(stage++, 4, QString::fromStdString(line))); },
                    stop);
                if (setup.cancelled || stop.stopRequested()) {
                    analysis->error = tr("cancelled");
                    return;
                }
                const nlohmann::json made = {{"source", "virtual glove"}, {"seed", options.seed}, {"operators", options.operators},
                                             {"repetitions", options.repetitions}, {"samples", setup.mapping.mapped}};
                for (synergy::SynergyBasis& b : graspBasesOf(setup)) analysis->bases.push_back({std::move(b), made, QString()});
                analysis->grasps = graspSetOf(setup, options.object);
                analysis->start = setup.start;
                int valid = 0;
                for (const auto& g : analysis->grasps.goals) valid += g.valid ? 1 : 0;
                analysis->summary = tr("grasps: %1 glove samples mapped (%2 unreachable), %3 families, %4 of %5 grasp goals on %6 collision-free")
                                        .arg(setup.mapping.mapped).arg(setup.mapping.unreachable).arg(setup.synergies.families.size())
                                        .arg(valid).arg(analysis->grasps.goals.size()).arg(QString::fromStdString(options.object));
            } catch (const std::exception& e) {
                analysis->error = QString::fromUtf8(e.what());
            }
        },
        [this, analysis] { emit graspsAnalysed(*analysis); });
}

bool AnalysisController::loadBases(const QStringList& files)
{
    return launch([files](const StopToken& stop, const JobRunner::Report&, std::vector<BasisSource>& bases, QStringList& errors) {
        for (const QString& file : files) {
            if (stop.stopRequested()) break;
            try {
                BasisSource source;
                source.basis = synergy::readBasisJson(file.toStdString());
                if (source.basis.name.empty()) source.basis.name = QFileInfo(file).baseName().toStdString();
                source.demonstrations = {{"source", "basis file"}, {"file", file.toStdString()}};
                bases.push_back(std::move(source));
            } catch (const std::exception& e) {
                errors << e.what();
            }
        }
    });
}

}  // namespace sinergia::app

namespace sinergia::app {
namespace {

/// A joint-space table (`time`, run columns, joint names), not a recording of wrist poses: its
/// header (the first line that is not a comment) has no `left_x` column.
bool isJointTable(const QString& file)
{
    std::ifstream in(file.toStdString());
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const auto header = splitCsvLine(line);
        return std::find(header.begin(), header.end(), "left_x") == header.end();
    }
    return false;
}

}  // namespace

bool AnalysisController::importRecordings(std::shared_ptr<const scene::Scene> scene, const QStringList& files)
{
    return launch([scene, files](const StopToken& stop, const JobRunner::Report& report, std::vector<BasisSource>& bases,
                                 QStringList& errors) {
        for (int i = 0; i < files.size() && !stop.stopRequested(); ++i) {
            const QString& file = files[i];
            report(JobProgress::ofSteps(i, int(files.size()), QFileInfo(file).fileName()));
            try {
                const bool bvh = file.endsWith(".bvh", Qt::CaseInsensitive);
                BasisSource source;
                if (!bvh && isJointTable(file)) {
                    // already in joint space (demo map's output): the basis of its samples
                    const synergy::JointTable table = synergy::readJointCsv(file.toStdString());
                    if (table.jointNames != scene->jointNames())
                        throw InputError(file.toStdString(), 0, "header", "the table's joints are not the scene's");
                    source.basis = synergy::computeSynergyBasis(table);
                    source.basis.name = QFileInfo(file).completeBaseName().toStdString();
                    const auto runs = synergy::tableRuns(table);
                    source.demonstrations = {{"source", "joint table"}, {"file", file.toStdString()},
                                             {"samples", table.samples.rows()}, {"runs", runs.size()},
                                             {"largest_step_rad", synergy::largestStepWithinRuns(table)}};
                    source.summary = QString("%1: %2 samples in %3 runs").arg(QFileInfo(file).fileName()).arg(table.samples.rows()).arg(runs.size());
                    bases.push_back(std::move(source));
                    continue;
                }
                const demos::Recording recording =
                    bvh ? demos::importBvh(*scene, file.toStdString()) : demos::readRecordingCsv(file.toStdString());
                // the person's rest posture: the scene's home, or its first named configuration
                const Eigen::VectorXd reference = scene->restConfiguration();
                const scene::TaskDefinition* task = scene->task(recording.task);
                const collision::CollisionWorld world(task ? scene->forTask(*task) : scene);
                demos::MappingOptions options;
                options.world = &world;
                options.dropColliding = true;
                const demos::MappingResult mapped = demos::mapRecording(*scene, recording, reference, options);
                if (mapped.joints.samples.rows() < 2) throw std::runtime_error(file.toStdString() + ": no sample could be mapped onto the robot");
                source.basis = synergy::computeSynergyBasis(mapped.joints);
                source.basis.name = task ? task->name : QFileInfo(file).baseName().toStdString();
                source.demonstrations = {{"source", bvh ? "BVH" : "recording"}, {"file", file.toStdString()},
                                         {"mapping", "collision-aware"}, {"mapped", demos::mappingSummaryJson(mapped, 5)}};
                source.summary = QFileInfo(file).fileName() + ": " + QString::fromStdString(demos::mappingSummaryText(mapped));
                bases.push_back(std::move(source));
            } catch (const std::exception& e) {
                errors << QString::fromUtf8(e.what());
            }
        }
    });
}

}  // namespace sinergia::app
