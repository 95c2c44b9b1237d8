// Frame rate of the workbench's 3-D view (issue: at least 30 frames per second for the dual-arm
// scene under Mesa's llvmpipe). Renders a 1280 x 800 view repeatedly and reports frames per
// second for: the floor grid alone (the baseline), the bundled dual-arm scene, the same with the
// start/goal ghosts and a path trace, and the real UR5 meshes when ../shared/data exists.
// Run under a display: xvfb-run -a -s "-screen 0 1600x1000x24" build/bench/bench_scene_view

#include "bench/bench_scenes.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "widgets/scene_view.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace {
using namespace sinergia;

struct Case {
    const char* name;
    std::shared_ptr<const scene::Scene> scene;
    bool extras = false;
};

/// Frames per second over `seconds` of back-to-back repaints (each frame finished by the GPU).
double measure(widgets::SceneView& view, double seconds)
{
    for (int i = 0; i < 10; ++i) view.repaint();  // warm-up: meshes uploaded, shaders compiled
    QElapsedTimer clock;
    const int first = view.framesRendered();
    clock.start();
    while (clock.elapsed() < seconds * 1000) {
        view.repaint();
        view.makeCurrent();
        QOpenGLContext::currentContext()->functions()->glFinish();
        QCoreApplication::processEvents();
    }
    return (view.framesRendered() - first) / (clock.elapsed() / 1000.0);
}

}  // namespace

int main(int argc, char** argv)
{
    sinergia::widgets::setDefaultSurfaceFormat();  // OpenGL 3.3 core, before the application exists
    QApplication app(argc, argv);

    std::vector<Case> cases;
    const auto bundled = scene::loadScene(bench::kDualArmScene);
    cases.push_back({"floor grid only (baseline)", nullptr});
    cases.push_back({"dual-arm scene, bundled geometry", bundled});
    cases.push_back({"dual-arm + start/goal ghosts + path trace", bundled, true});
    if (const std::string meshes = bench::meshScene(); !meshes.empty())
        cases.push_back({"dual-arm scene, real UR5 meshes", scene::loadScene(meshes)});
    else
        std::printf("(../shared/data not found: the real-mesh case is skipped)\n");

    widgets::SceneView view;
    const int width = argc > 1 ? std::atoi(argv[1]) : 1280, height = argc > 2 ? std::atoi(argv[2]) : 800;
    view.resize(width, height);
    view.show();
    QCoreApplication::processEvents();
    const char* renderer = nullptr;
    std::printf("%-45s %10s %10s\n", "case", "fps", "x grid");
    double baseline = 0;
    for (const Case& c : cases) {
        view.setScene(c.scene);
        if (c.scene) {
            const auto home = c.scene->namedConfiguration("home").value_or(Eigen::VectorXd::Zero(c.scene->dofCount()));
            view.setConfiguration({home.data(), home.data() + home.size()});
            std::vector<double> ghost(home.data(), home.data() + home.size());
            for (double& v : ghost) v += 0.3;
            view.setGhost(widgets::SceneView::Ghost::Start, ghost, c.extras);
            view.setGhost(widgets::SceneView::Ghost::Goal, {home.data(), home.data() + home.size()}, c.extras);
            widgets::ViewTrace trace;
            for (int i = 0; c.extras && i < 400; ++i) {
                trace.points.emplace_back(0.3f * std::cos(i * 0.05f), 0.4f + 0.2f * std::sin(i * 0.05f), 0.5f + 0.001f * i);
                trace.colors.push_back(QColor::fromHsvF(i / 400.f, 0.8f, 0.9f));
            }
            view.setTraces(c.extras ? std::vector<widgets::ViewTrace>{trace} : std::vector<widgets::ViewTrace>{});
        }
        const double fps = measure(view, 3.0);
        if (baseline == 0) baseline = fps;
        if (!renderer) {
            view.makeCurrent();
            renderer = reinterpret_cast<const char*>(QOpenGLContext::currentContext()->functions()->glGetString(GL_RENDERER));
        }
        std::printf("%-45s %10.1f %10.2f\n", c.name, fps, fps / baseline);
    }
    std::printf("renderer: %s, view %d x %d\n", renderer ? renderer : "?", width, height);
    return 0;
}
