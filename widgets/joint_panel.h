#pragma once

#include <QWidget>

#include <string>
#include <vector>

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QSlider;
class QLabel;
class QScrollArea;

namespace sinergia::widgets {

/// A slider and a spin box per joint, in degrees or radians, for the configuration chosen in
/// the slot selector (current, start, goal); named configurations apply to that slot.
class JointPanel : public QWidget {
    Q_OBJECT
public:
    explicit JointPanel(QWidget* parent = nullptr);

    /// Joint names and limits [rad or m]; rebuilds the rows. `linear` marks the prismatic joints
    /// (a mobile base's x and y), shown in m whatever the degrees box says; empty: none. A
    /// robot prefix every name shares ("mobile/") is left out of the rows' labels (their tool
    /// tips name the joint in full), and the panel is at least as wide as its rows.
    void setJoints(const std::vector<std::string>& names, const std::vector<double>& lower, const std::vector<double>& upper,
                   const std::vector<bool>& linear = {});
    /// Values [rad] shown for the selected slot (no valuesEdited is emitted).
    void setValues(const std::vector<double>& values);
    std::vector<double> values() const { return m_values; }
    void setNamedConfigurations(const QStringList& names);
    /// 0 current, 1 start, 2 goal.
    int slot() const;
    void setSlot(int slot);
    bool degrees() const;
    void setDegrees(bool degrees);
    /// The spin box of joint i (for tests and keyboard users).
    QDoubleSpinBox* spinBox(int i) const { return m_spins[size_t(i)]; }
    QSlider* slider(int i) const { return m_sliders[size_t(i)]; }
    QLabel* label(int i) const { return m_labels[size_t(i)]; }
    QScrollArea* rowsArea() const { return m_scroll; }

signals:
    void valuesEdited(const std::vector<double>& values);
    void slotChanged(int slot);
    void namedConfigurationChosen(const QString& name);

private:
    void refresh();
    void edit(int joint, double radians);
    double toShown(size_t joint, double value) const;
    double fromShown(size_t joint, double shown) const;

    QComboBox* m_slot = nullptr;
    QComboBox* m_named = nullptr;
    QCheckBox* m_degrees = nullptr;
    QWidget* m_rows = nullptr;
    QScrollArea* m_scroll = nullptr;
    int m_setMinimumWidth = -1;  ///< the minimum width set before the first rows, -1 until then
    std::vector<QLabel*> m_labels;
    std::vector<QSlider*> m_sliders;
    std::vector<QDoubleSpinBox*> m_spins;
    std::vector<double> m_lower, m_upper, m_values;
    std::vector<bool> m_linear;
    bool m_updating = false;
};

}  // namespace sinergia::widgets
