#pragma once

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QPushButton;

namespace sinergia::widgets {

/// A hand target (position [m] and roll-pitch-yaw [deg] in the world frame) for one robot,
/// and the list of IK solutions to pick from.
class IkPanel : public QWidget {
    Q_OBJECT
public:
    explicit IkPanel(QWidget* parent = nullptr);

    void setRobots(const QStringList& robots);
    int robot() const;
    /// x, y, z [m], roll, pitch, yaw [rad].
    std::array<double, 6> target() const;
    void setTarget(const std::array<double, 6>& target);
    /// One line per solution (e.g. "#1  collision-free, 0.42 rad away"); disabled rows cannot be chosen.
    void setSolutions(const QStringList& labels, const std::vector<bool>& usable);
    QListWidget* solutions() const { return m_solutions; }
    QPushButton* solveButton() const { return m_solve; }

signals:
    void fromCurrentRequested(int robot);
    void solveRequested(int robot, const std::array<double, 6>& target);
    void solutionChosen(int index);

private:
    QComboBox* m_robot = nullptr;
    std::array<QDoubleSpinBox*, 6> m_fields{};
    QPushButton* m_solve = nullptr;
    QListWidget* m_solutions = nullptr;
};

}  // namespace sinergia::widgets
