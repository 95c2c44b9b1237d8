#include "widgets/parameter_editor.h"

#include "core/planning/planner_registry.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

#include <cmath>
#include <sstream>

namespace sinergia::widgets {

ParameterEditor::ParameterEditor(QWidget* parent) : QWidget(parent), m_form(new QFormLayout(this))
{
    m_form->setContentsMargins(0, 0, 0, 0);
}

void ParameterEditor::setDeclarations(const std::vector<planning::ParamDecl>& declarations)
{
    while (m_form->rowCount() > 0) m_form->removeRow(0);
    m_fields.clear();
    for (const auto& d : declarations) {
        Field field{d.name, int(d.type), d.defaultValue, nullptr};
        const QString help = QString::fromStdString(d.help) +
                             QString(" [%1, %2], default %3").arg(d.minimum).arg(d.maximum).arg(d.defaultValue);
        switch (d.type) {
        case planning::ParamType::Real: {
            auto* spin = new QDoubleSpinBox;
            spin->setDecimals(5);
            spin->setRange(d.minimum, d.maximum);
            spin->setSingleStep((d.maximum - d.minimum) / 100.0);
            spin->setValue(d.defaultValue);
            // the minimum may stand for a choice left to the planner: say so instead of "0.00000"
            if (!d.minimumMeans.empty()) spin->setSpecialValueText(QString::fromStdString(d.minimumMeans));
            connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ParameterEditor::edited);
            field.widget = spin;
            break;
        }
        case planning::ParamType::Integer: {
            auto* spin = new QSpinBox;
            spin->setRange(int(std::max(-2e9, d.minimum)), int(std::min(2e9, d.maximum)));
            spin->setValue(int(d.defaultValue));
            connect(spin, qOverload<int>(&QSpinBox::valueChanged), this, &ParameterEditor::edited);
            field.widget = spin;
            break;
        }
        case planning::ParamType::Bool: {
            auto* check = new QCheckBox;
            check->setChecked(d.defaultValue != 0.0);
            connect(check, &QCheckBox::toggled, this, &ParameterEditor::edited);
            field.widget = check;
            break;
        }
        }
        field.widget->setToolTip(help);
        field.widget->setObjectName(QString::fromStdString(d.name));
        auto* label = new QLabel(QString::fromStdString(d.name));
        label->setToolTip(help);
        m_form->addRow(label, field.widget);
        m_fields.push_back(field);
    }
}

double ParameterEditor::valueOf(const Field& field) const
{
    if (auto* real = qobject_cast<QDoubleSpinBox*>(field.widget)) return real->value();
    if (auto* integer = qobject_cast<QSpinBox*>(field.widget)) return integer->value();
    if (auto* check = qobject_cast<QCheckBox*>(field.widget)) return check->isChecked() ? 1.0 : 0.0;
    return field.defaultValue;
}

void ParameterEditor::setValueOf(const Field& field, double value)
{
    if (auto* real = qobject_cast<QDoubleSpinBox*>(field.widget)) real->setValue(value);
    else if (auto* integer = qobject_cast<QSpinBox*>(field.widget)) integer->setValue(int(std::lround(value)));
    else if (auto* check = qobject_cast<QCheckBox*>(field.widget)) check->setChecked(value != 0.0);
}

std::map<std::string, std::string> ParameterEditor::values() const
{
    std::map<std::string, std::string> out;
    for (const Field& field : m_fields) {
        const double v = valueOf(field);
        if (v == field.defaultValue) continue;
        std::ostringstream text;
        text.precision(10);
        if (field.type == int(planning::ParamType::Bool)) text << (v != 0.0 ? "true" : "false");
        else if (field.type == int(planning::ParamType::Integer)) text << (long long)std::llround(v);
        else text << v;
        out[field.name] = text.str();
    }
    return out;
}

void ParameterEditor::setValues(const std::map<std::string, std::string>& values)
{
    for (const Field& field : m_fields) {
        auto it = values.find(field.name);
        if (it == values.end()) continue;
        const std::string& text = it->second;
        if (text == "true") setValueOf(field, 1.0);
        else if (text == "false") setValueOf(field, 0.0);
        else {
            try {
                setValueOf(field, std::stod(text));
            } catch (const std::exception&) {
                // left at its value: the registry names the bad text when a run starts
            }
        }
    }
}

void ParameterEditor::resetToDefaults()
{
    for (const Field& field : m_fields) setValueOf(field, field.defaultValue);
}

QWidget* ParameterEditor::field(const std::string& name) const
{
    for (const Field& f : m_fields)
        if (f.name == name) return f.widget;
    return nullptr;
}

}  // namespace sinergia::widgets
