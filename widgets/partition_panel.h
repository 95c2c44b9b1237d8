#pragma once

#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;

namespace sinergia::synergy {
struct VelocityPartition;
}

namespace sinergia::widgets {

class PlotWidget;

/// The velocity partition's cells projected on two chosen joints, with the shown path on top
/// (coloured by eta).
class PartitionPanel : public QWidget {
    Q_OBJECT
public:
    explicit PartitionPanel(QWidget* parent = nullptr);

    void setPartition(std::shared_ptr<const synergy::VelocityPartition> partition);
    /// Full configurations of the path and eta per segment (may be empty).
    void setPath(std::vector<std::vector<double>> path, std::vector<double> eta);
    void setJoints(int a, int b);
    PlotWidget* plot() const { return m_plot; }

private:
    void refresh();

    QComboBox* m_a = nullptr;
    QComboBox* m_b = nullptr;
    PlotWidget* m_plot = nullptr;
    std::shared_ptr<const synergy::VelocityPartition> m_partition;
    std::vector<std::vector<double>> m_path;
    std::vector<double> m_eta;
};

}  // namespace sinergia::widgets
