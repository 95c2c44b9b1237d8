#pragma once

#include <QWidget>

#include <vector>

class QComboBox;
class QGroupBox;
class QListWidget;
class QLabel;
class QTableWidget;
class QPushButton;
class QProgressBar;
class QSpinBox;

namespace sinergia::widgets {

/// The scene's tasks; demonstrate them and compute their synergy bases (in the background),
/// or open basis files. For a robot with a hand, the grasps: demonstrate them, and their
/// phases and families.
class TasksPanel : public QWidget {
    Q_OBJECT
public:
    explicit TasksPanel(QWidget* parent = nullptr);

    void setTasks(const QStringList& tasks);
    QStringList selectedTasks() const;
    quint32 seed() const;
    int operators() const;
    void setOperators(int operators);
    int executions() const;
    void setBusy(bool busy);
    void showProgress(int done, int total, const QString& current);
    void showStatus(const QString& text);
    QPushButton* computeButton() const { return m_compute; }

    /// Grasps (a scene whose robot has a hand): the objects the grasp goals may take; none hides the group.
    void setGraspObjects(const QStringList& objects);
    QString graspObject() const;
    int graspRepetitions() const;
    void setGraspRepetitions(int repetitions);
    /// The goals' hands closed onto the object (true, the default) or at the families' mean postures.
    bool graspContact() const;
    void setGraspContact(bool contact);
    /// The phases-and-families table: one row per demonstrated grasp type, and a summary line.
    void showGraspTable(const QStringList& headers, const std::vector<QStringList>& rows, const QString& summary);
    QPushButton* graspButton() const { return m_grasp; }
    QTableWidget* graspTable() const { return m_graspTable; }

signals:
    void computeRequested(const QStringList& tasks);
    void openBasesRequested();
    void importRequested();
    /// Demonstrate the grasps and compute their phases, families, synergies and goals.
    void graspsRequested();
    void cancelRequested();

private:
    QListWidget* m_list = nullptr;
    QSpinBox* m_seed = nullptr;
    QSpinBox* m_operators = nullptr;
    QSpinBox* m_executions = nullptr;
    QPushButton* m_compute = nullptr;
    QPushButton* m_all = nullptr;
    QPushButton* m_open = nullptr;
    QPushButton* m_import = nullptr;
    QPushButton* m_cancel = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QGroupBox* m_grasps = nullptr;
    QComboBox* m_graspObject = nullptr;
    QComboBox* m_graspHand = nullptr;
    QSpinBox* m_repetitions = nullptr;
    QPushButton* m_grasp = nullptr;
    QTableWidget* m_graspTable = nullptr;
    QLabel* m_graspSummary = nullptr;
};

}  // namespace sinergia::widgets
