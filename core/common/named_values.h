#pragma once

#include "core/common/error.h"

#include <initializer_list>
#include <string>

namespace sinergia {

/// The value of `values` whose name (`nameOf`) is `name`: how every option that names one of a
/// few choices (`--metric radians|ranges`, ...) is read.
/// @throws InputError naming `field`: "'x' is not a, b or c" (the names in the order given).
template <class Value>
Value valueFromName(const std::string& name, std::initializer_list<Value> values, const char* (*nameOf)(Value), const std::string& field)
{
    std::string names;
    size_t k = 0;
    for (Value v : values) {
        if (name == nameOf(v)) return v;
        names += (k == 0 ? "" : k + 1 == values.size() ? " or " : ", ") + std::string(nameOf(v));
        ++k;
    }
    throw InputError("", 0, field, "'" + name + "' is not " + names);
}

}  // namespace sinergia
