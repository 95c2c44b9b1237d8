#pragma once

#include <QWidget>

#include <map>
#include <string>
#include <vector>

class QFormLayout;

namespace sinergia::planning {
struct ParamDecl;
}

namespace sinergia::widgets {

/// Edits any planner's parameters from their declarations: a spin box for reals and integers
/// (range and default from the declaration), a check box for booleans, the help as tooltip.
class ParameterEditor : public QWidget {
    Q_OBJECT
public:
    explicit ParameterEditor(QWidget* parent = nullptr);

    void setDeclarations(const std::vector<planning::ParamDecl>& declarations);
    /// The values as text, the way the registry takes them (only parameters that differ from their default).
    std::map<std::string, std::string> values() const;
    /// Sets values (unknown names are ignored: the registry reports them when a run starts).
    void setValues(const std::map<std::string, std::string>& values);
    void resetToDefaults();
    int count() const { return int(m_fields.size()); }
    QWidget* field(const std::string& name) const;

signals:
    void edited();

private:
    struct Field {
        std::string name;
        int type = 0;  ///< planning::ParamType
        double defaultValue = 0.0;
        QWidget* widget = nullptr;
    };
    double valueOf(const Field& field) const;
    void setValueOf(const Field& field, double value);

    QFormLayout* m_form = nullptr;
    std::vector<Field> m_fields;
};

}  // namespace sinergia::widgets
