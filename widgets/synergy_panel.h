#pragma once

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QVBoxLayout;

namespace sinergia::synergy {
struct SynergyBasis;
}

namespace sinergia::widgets {

class PlotWidget;

/// A basis's variance spectrum (bars, accumulated line, 1 - beta, q) and one slider per kept
/// PMD that moves the robot along it around mu; shows the current configuration's distance to B_q.
class SynergyPanel : public QWidget {
    Q_OBJECT
public:
    explicit SynergyPanel(QWidget* parent = nullptr);

    void setBasisNames(const QStringList& names);
    QString basisName() const;
    void setBasisName(const QString& name);
    /// The basis shown (nullptr: none); the sliders go to z = 0. The basis must outlive the panel's use of it.
    void showBasis(const synergy::SynergyBasis* basis);
    /// Distance of the current configuration to B_q [rad], < 0: unknown.
    void setDistance(double distance);
    /// Subspace coordinates z [in units of sigma_j], size q.
    std::vector<double> coordinates() const;
    QSlider* slider(int j) const { return m_sliders[size_t(j)]; }
    PlotWidget* spectrum() const { return m_plot; }

signals:
    void basisChosen(const QString& name);
    void coordinatesEdited(const std::vector<double>& z);

private:
    QComboBox* m_basis = nullptr;
    PlotWidget* m_plot = nullptr;
    QVBoxLayout* m_sliderLayout = nullptr;
    std::vector<QSlider*> m_sliders;
    std::vector<QLabel*> m_labels;
    QLabel* m_distance = nullptr;
    double m_lambda = 1.0;
};

}  // namespace sinergia::widgets
