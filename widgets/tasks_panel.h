#pragma once

#include <QWidget>

class QListWidget;
class QLabel;
class QPushButton;
class QProgressBar;
class QSpinBox;

namespace sinergia::widgets {

/// The scene's tasks; demonstrate them and compute their synergy bases (in the background),
/// or open basis files.
class TasksPanel : public QWidget {
    Q_OBJECT
public:
    explicit TasksPanel(QWidget* parent = nullptr);

    void setTasks(const QStringList& tasks);
    QStringList selectedTasks() const;
    quint32 seed() const;
    int operators() const;
    int executions() const;
    void setBusy(bool busy);
    void showProgress(int done, int total, const QString& current);
    void showStatus(const QString& text);
    QPushButton* computeButton() const { return m_compute; }

signals:
    void computeRequested(const QStringList& tasks);
    void openBasesRequested();
    void importRequested();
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
};

}  // namespace sinergia::widgets
