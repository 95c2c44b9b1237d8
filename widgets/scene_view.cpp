#include "widgets/scene_view.h"

#include "widgets/scene_view_shaders.h"

#include "core/model/kinematics.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"
#include "core/scene/scene_meshes.h"

#include <QMouseEvent>
#include <QOpenGLShaderProgram>
#include <QVector2D>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace sinergia::widgets {
namespace {

QMatrix4x4 toQt(const Eigen::Isometry3d& pose)
{
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = static_cast<float>(pose.matrix()(r, c));
    return m;
}

QColor colorOf(const Eigen::Vector4f& rgba)
{
    return QColor::fromRgbF(rgba[0], rgba[1], rgba[2], rgba[3]);
}

float boundingRadius(const RenderMesh& mesh)
{
    float r = 0.f;
    for (size_t i = 0; i + 5 < mesh.vertices.size(); i += 6)
        r = std::max(r, QVector3D(mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]).length());
    return r;
}

void pushLine(std::vector<float>& data, const QVector3D& a, const QVector3D& b, const QColor& ca, const QColor& cb)
{
    for (const auto& [p, c] : {std::pair{a, ca}, std::pair{b, cb}}) {
        data.insert(data.end(), {p.x(), p.y(), p.z(), float(c.redF()), float(c.greenF()), float(c.blueF())});
    }
}

}  // namespace

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSwapInterval(0);
    QSurfaceFormat::setDefaultFormat(format);
}

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent)
{
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
}

SceneView::~SceneView()
{
    if (!m_glReady) return;
    makeCurrent();
    for (auto& [key, mesh] : m_gpu) {
        glDeleteBuffers(1, &mesh.vbo);
        glDeleteVertexArrays(1, &mesh.vao);
    }
    glDeleteBuffers(1, &m_lineVbo);
    glDeleteVertexArrays(1, &m_lineVao);
    m_meshProgram.reset();
    m_lineProgram.reset();
    doneCurrent();
}

void SceneView::setScene(std::shared_ptr<const scene::Scene> scene, std::shared_ptr<const MeshLibrary> meshes)
{
    m_scene = std::move(scene);
    if (meshes)
        for (const auto& [key, mesh] : *meshes) m_meshes.emplace(key, mesh);
    // the configuration the window shows first, so that the fit frames it (a mobile base stands
    // away from its zero)
    m_q.clear();
    if (m_scene) {
        const Eigen::VectorXd rest = m_scene->restConfiguration();
        m_q.assign(rest.data(), rest.data() + rest.size());
    }
    m_ghostVisible = {false, false};
    m_traces.clear();
    m_highlighted.clear();
    rebuildItems();
    fitToScene();
}

void SceneView::rebuildItems()
{
    m_items.clear();
    if (!m_scene) return;
    auto add = [&](const geometry::PlacedShape& shape, int robot, int link, const QString& body, const QString& robotName,
                   bool collision) {
        Item item;
        item.robot = robot;
        item.link = link;
        item.local = toQt(shape.origin);
        item.color = colorOf(shape.rgba);
        item.body = body;
        item.robotName = robotName;
        item.collision = collision;
        item.meshKey = geometry::shapeKey(shape.shape);
        auto& mesh = m_meshes[item.meshKey];
        if (!mesh) mesh = geometry::tessellate(shape.shape);
        item.radius = boundingRadius(*mesh);
        m_items.push_back(std::move(item));
    };
    const auto& robots = m_scene->robots();
    for (int r = 0; r < int(robots.size()); ++r) {
        const QString robotName = QString::fromStdString(robots[size_t(r)].name);
        const auto& links = robots[size_t(r)].model->links();
        for (int l = 0; l < int(links.size()); ++l) {
            const QString body = robotName + "/" + QString::fromStdString(links[size_t(l)].name);
            for (const auto& s : links[size_t(l)].collisions) add(s, r, l, body, robotName, true);
            // links without visual geometry are shown with their collision geometry
            const auto& visuals = links[size_t(l)].visuals.empty() ? links[size_t(l)].collisions : links[size_t(l)].visuals;
            for (const auto& s : visuals) add(s, r, l, body, robotName, false);
        }
    }
    for (const auto* bodies : {&m_scene->obstacles(), &m_scene->objects()}) {
        for (const auto& b : *bodies) {
            const QString name = QString::fromStdString(b.name);
            add(b.shape, -1, -1, name, QString(), true);
            add(b.shape, -1, -1, name, QString(), false);
        }
    }
    update();
}

void SceneView::setConfiguration(const std::vector<double>& q)
{
    if (m_scene && int(q.size()) == m_scene->dofCount()) m_q = q;
    update();
}

void SceneView::setGhost(Ghost ghost, const std::vector<double>& q, bool visible)
{
    const size_t i = static_cast<size_t>(ghost);
    m_ghostVisible[i] = visible && m_scene && int(q.size()) == m_scene->dofCount();
    if (m_ghostVisible[i]) m_ghost[i] = q;
    update();
}

void SceneView::setHighlighted(const QStringList& bodies)
{
    m_highlighted = bodies;
    update();
}

void SceneView::setSelected(const QString& name)
{
    m_selected = name;
    update();
}

void SceneView::setTraces(std::vector<ViewTrace> traces)
{
    m_traces = std::move(traces);
    update();
}

void SceneView::setCollisionGeometry(bool collision)
{
    m_collisionGeometry = collision;
    update();
}

void SceneView::setGridVisible(bool visible)
{
    m_grid = visible;
    update();
}

void SceneView::fitToScene()
{
    if (!m_scene || m_items.empty()) return;
    const auto poses = linkPoses(m_q);
    QVector3D lo(1e9f, 1e9f, 1e9f), hi(-1e9f, -1e9f, -1e9f);
    for (const Item& item : m_items) {
        const QMatrix4x4 frame = item.robot < 0 ? QMatrix4x4() : poses[size_t(item.robot)][size_t(item.link)];
        const QVector3D c = (frame * item.local).map(QVector3D(0, 0, 0));
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], c[i] - item.radius);
            hi[i] = std::max(hi[i], c[i] + item.radius);
        }
    }
    m_target = (lo + hi) / 2;
    m_distance = std::max(0.5f, (hi - lo).length() * 1.3f);  // the bounding sphere within the 40 degree field, nearly
    update();
}

void SceneView::setPreset(Preset preset)
{
    switch (preset) {
    // the bundled scenes face +y: "front" looks at the robots from across the table
    case Preset::Front: m_yaw = 90.f; m_pitch = 10.f; break;
    case Preset::Side: m_yaw = 0.f; m_pitch = 10.f; break;
    case Preset::Top: m_yaw = 90.f; m_pitch = 89.f; break;
    case Preset::Iso: m_yaw = 55.f; m_pitch = 28.f; break;
    }
    update();
}

void SceneView::setViewAngles(float yawDegrees, float pitchDegrees)
{
    m_yaw = yawDegrees;
    m_pitch = std::clamp(pitchDegrees, -89.f, 89.f);
    update();
}

std::vector<std::vector<QMatrix4x4>> SceneView::linkPoses(const std::vector<double>& q) const
{
    std::vector<std::vector<QMatrix4x4>> out;
    if (!m_scene) return out;
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& robot : m_scene->robots()) {
        model::computeLinkPoses(*robot.model, robot.base, q.data() + robot.dofOffset, poses);
        std::vector<QMatrix4x4> converted;
        converted.reserve(poses.size());
        for (const auto& p : poses) converted.push_back(toQt(p));
        out.push_back(std::move(converted));
    }
    return out;
}

QVector3D SceneView::eye() const
{
    const float yaw = qDegreesToRadians(m_yaw), pitch = qDegreesToRadians(m_pitch);
    return m_target + m_distance * QVector3D(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

QMatrix4x4 SceneView::viewMatrix() const
{
    QMatrix4x4 view;
    view.lookAt(eye(), m_target, QVector3D(0, 0, 1));
    return view;
}

QMatrix4x4 SceneView::projectionMatrix() const
{
    QMatrix4x4 projection;
    projection.perspective(40.f, float(std::max(1, width())) / float(std::max(1, height())), 0.01f, 100.f);
    return projection;
}

void SceneView::initializeGL()
{
    initializeOpenGLFunctions();
    m_meshProgram = std::make_unique<QOpenGLShaderProgram>();
    m_meshProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kMeshVertex);
    m_meshProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kMeshFragment);
    m_meshProgram->link();
    m_lineProgram = std::make_unique<QOpenGLShaderProgram>();
    m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kLineVertex);
    m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Geometry, shaders::kLineGeometry);
    m_lineProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kLineFragment);
    m_lineProgram->link();
    glGenVertexArrays(1, &m_lineVao);
    glGenBuffers(1, &m_lineVbo);
    glEnable(GL_DEPTH_TEST);
    m_glReady = true;
}

void SceneView::resizeGL(int, int) {}

SceneView::GpuMesh& SceneView::gpuMesh(const std::string& key)
{
    GpuMesh& gpu = m_gpu[key];
    if (gpu.vao != 0) return gpu;
    const RenderMesh& mesh = *m_meshes.at(key);
    glGenVertexArrays(1, &gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    gpu.count = mesh.vertexCount();
    return gpu;
}

void SceneView::drawRobotItems(const std::vector<std::vector<QMatrix4x4>>& poses, const QMatrix4x4& viewProjection,
                               float alpha, bool robotsOnly, const QColor* tint)
{
    m_meshProgram->setUniformValue("viewProjection", viewProjection);
    for (const Item& item : m_items) {
        if (item.collision != m_collisionGeometry) continue;
        if (robotsOnly && item.robot < 0) continue;
        QColor color = tint ? *tint : item.color;
        if (!tint && m_highlighted.contains(item.body)) color = QColor(230, 40, 40);
        else if (!tint && !m_selected.isEmpty() && (item.body == m_selected || item.robotName == m_selected))
            color = QColor(60, 170, 255);
        const QMatrix4x4 model = (item.robot < 0 ? QMatrix4x4() : poses[size_t(item.robot)][size_t(item.link)]) * item.local;
        m_meshProgram->setUniformValue("model", model);
        m_meshProgram->setUniformValue("color", QVector4D(float(color.redF()), float(color.greenF()), float(color.blueF()),
                                                          alpha < 1.f ? alpha : float(color.alphaF())));
        const GpuMesh& gpu = gpuMesh(item.meshKey);
        glBindVertexArray(gpu.vao);
        glDrawArrays(GL_TRIANGLES, 0, gpu.count);
    }
    glBindVertexArray(0);
}

void SceneView::drawLines(const std::vector<float>& data, const QMatrix4x4& viewProjection, float lineWidth)
{
    if (data.empty()) return;
    m_lineProgram->bind();
    m_lineProgram->setUniformValue("viewProjection", viewProjection);
    // half sizes in pixels: NDC spans 2 units over the viewport
    const float ratio = float(devicePixelRatioF());
    m_lineProgram->setUniformValue("viewport", QVector2D(0.5f * float(width()) * ratio, 0.5f * float(height()) * ratio));
    m_lineProgram->setUniformValue("width", 0.5f * lineWidth * ratio);
    glBindVertexArray(m_lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, m_lineVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glDrawArrays(GL_LINES, 0, GLsizei(data.size() / 6));
    glBindVertexArray(0);
}

void SceneView::paintGL()
{
    ++m_frames;
    glClearColor(0.93f, 0.94f, 0.96f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    const QMatrix4x4 viewProjection = projectionMatrix() * viewMatrix();

    std::vector<float> lines;
    if (m_grid) {
        const QColor grid(185, 188, 195), axisX(200, 60, 60), axisY(60, 160, 60);
        for (int i = -10; i <= 10; ++i) {
            const float t = 0.1f * float(i);
            pushLine(lines, {t, -1.f, 0.f}, {t, 1.f, 0.f}, i == 0 ? axisY : grid, i == 0 ? axisY : grid);
            pushLine(lines, {-1.f, t, 0.f}, {1.f, t, 0.f}, i == 0 ? axisX : grid, i == 0 ? axisX : grid);
        }
    }
    drawLines(lines, viewProjection, 1.f);
    if (!m_scene) return;
    m_meshProgram->bind();
    drawRobotItems(linkPoses(m_q), viewProjection, 1.f, false, nullptr);

    // ghosts: translucent, without writing depth so the robot behind stays visible
    glEnable(GL_BLEND);
    // colour blends; the framebuffer's alpha stays 1 so the window composes it opaque
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    const std::array<QColor, 2> ghostColors{{QColor(60, 200, 90), QColor(240, 150, 40)}};
    for (size_t g = 0; g < 2; ++g)
        if (m_ghostVisible[g]) drawRobotItems(linkPoses(m_ghost[g]), viewProjection, 0.28f, true, &ghostColors[g]);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    m_meshProgram->release();

    // path traces last, without depth test, so they stay visible through the robot
    lines.clear();
    for (const ViewTrace& trace : m_traces)
        for (size_t i = 1; i < trace.points.size(); ++i)
            pushLine(lines, trace.points[i - 1], trace.points[i], trace.colors[i - 1], trace.colors[i]);
    glDisable(GL_DEPTH_TEST);
    drawLines(lines, viewProjection, 4.f);
    glEnable(GL_DEPTH_TEST);
}

void SceneView::mousePressEvent(QMouseEvent* event)
{
    m_lastMouse = event->position().toPoint();
}

void SceneView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint delta = event->position().toPoint() - m_lastMouse;
    m_lastMouse = event->position().toPoint();
    if (event->buttons() & Qt::LeftButton) {
        m_yaw -= 0.4f * float(delta.x());
        m_pitch = std::clamp(m_pitch + 0.4f * float(delta.y()), -89.f, 89.f);
    } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
        const QVector3D forward = (m_target - eye()).normalized();
        const QVector3D right = QVector3D::crossProduct(forward, QVector3D(0, 0, 1)).normalized();
        const QVector3D up = QVector3D::crossProduct(right, forward);
        const float scale = m_distance * 0.0015f;
        m_target += (-float(delta.x()) * right + float(delta.y()) * up) * scale;
    }
    update();
}

void SceneView::wheelEvent(QWheelEvent* event)
{
    m_distance = std::clamp(m_distance * std::pow(0.999f, float(event->angleDelta().y())), 0.05f, 50.f);
    update();
}

}  // namespace sinergia::widgets
