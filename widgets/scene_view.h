#pragma once

#include "core/scene/scene_meshes.h"

#include <QColor>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>
#include <QMatrix4x4>
#include <QStringList>
#include <QVector3D>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

class QOpenGLShaderProgram;

namespace sinergia::scene {
class Scene;
}

namespace sinergia::widgets {

using MeshLibrary = scene::MeshLibrary;
using geometry::RenderMesh;

/// Sets the application's default OpenGL format for the view (3.3 core, 24-bit depth, no
/// multisampling, no vertical sync); call before the QApplication is created.
void setDefaultSurfaceFormat();

/// A polyline drawn in the view, one colour per point (e.g. an end-effector trace coloured by eta).
struct ViewTrace {
    std::vector<QVector3D> points;  ///< world frame [m]
    std::vector<QColor> colors;     ///< same size as points
};

/// The 3-D view (OpenGL 3.3 core): robots, obstacles, objects, a floor grid; orbit (left drag),
/// pan (right or middle drag), zoom (wheel); colliding bodies in red, start and goal as
/// translucent ghosts, path traces as lines.
class SceneView : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
    Q_OBJECT
public:
    enum class Preset { Front, Side, Top, Iso };
    enum class Ghost { Start = 0, Goal = 1 };

    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    /// Shows a scene with its tessellated shapes (see tessellateScene, prepared off the GUI
    /// thread); shapes missing from `meshes` are tessellated here.
    void setScene(std::shared_ptr<const scene::Scene> scene, std::shared_ptr<const MeshLibrary> meshes = {});
    /// Joint values [rad] of the whole scene, size == scene.dofCount().
    void setConfiguration(const std::vector<double>& q);
    void setGhost(Ghost ghost, const std::vector<double>& q, bool visible);
    /// Bodies drawn in red (collision body names: "robot/link" or the obstacle's name).
    void setHighlighted(const QStringList& bodies);
    /// A body or robot drawn in the selection colour ("robot", "robot/link" or an obstacle).
    void setSelected(const QString& name);
    void setTraces(std::vector<ViewTrace> traces);
    void setCollisionGeometry(bool collision);
    bool collisionGeometry() const { return m_collisionGeometry; }
    void setGridVisible(bool visible);

    void fitToScene();
    void setPreset(Preset preset);
    /// Looks at the target from `yawDegrees` about the world's z (0: from +x, 90: from +y) and
    /// `pitchDegrees` above the horizon (clamped to +-89).
    void setViewAngles(float yawDegrees, float pitchDegrees);

    /// Frames drawn since construction (for tests and the frame-rate benchmark).
    int framesRendered() const { return m_frames; }
    QStringList highlighted() const { return m_highlighted; }
    QString selected() const { return m_selected; }

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct GpuMesh {
        unsigned vao = 0, vbo = 0;
        int count = 0;
    };
    struct Item {
        int robot = -1;          ///< -1: fixed in the world
        int link = -1;
        QMatrix4x4 local;        ///< link (or world) <- shape
        QColor color;
        QString body;            ///< collision body name
        QString robotName;
        bool collision = false;  ///< collision geometry (else visual)
        std::string meshKey;
        float radius = 0.f;      ///< bounding radius of the mesh [m]
    };

    void rebuildItems();
    GpuMesh& gpuMesh(const std::string& key);
    std::vector<std::vector<QMatrix4x4>> linkPoses(const std::vector<double>& q) const;
    void drawRobotItems(const std::vector<std::vector<QMatrix4x4>>& poses, const QMatrix4x4& viewProjection,
                        float alpha, bool robotsOnly, const QColor* tint);
    /// Line segments (pairs of position + colour) `lineWidth` pixels wide.
    void drawLines(const std::vector<float>& data, const QMatrix4x4& viewProjection, float lineWidth);
    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix() const;
    QVector3D eye() const;

    std::shared_ptr<const scene::Scene> m_scene;
    std::vector<Item> m_items;
    std::map<std::string, std::shared_ptr<const RenderMesh>> m_meshes;
    std::map<std::string, GpuMesh> m_gpu;
    std::vector<double> m_q;
    std::array<std::vector<double>, 2> m_ghost;
    std::array<bool, 2> m_ghostVisible{{false, false}};
    QStringList m_highlighted;
    QString m_selected;
    std::vector<ViewTrace> m_traces;
    bool m_collisionGeometry = false;
    bool m_grid = true;

    std::unique_ptr<QOpenGLShaderProgram> m_meshProgram, m_lineProgram;
    unsigned m_lineVao = 0, m_lineVbo = 0;
    bool m_glReady = false;
    int m_frames = 0;

    QVector3D m_target{0, 0, 0.5f};
    float m_distance = 3.f, m_yaw = 55.f, m_pitch = 28.f;
    QPoint m_lastMouse;
};

}  // namespace sinergia::widgets
