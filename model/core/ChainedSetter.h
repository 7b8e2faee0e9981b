#pragma once
// One chained setter of an options struct, so that a configuration reads as one expression, as
// torch's `Conv2dOptions(...).stride(2)` does: inside `struct ViewOptions { double height_m = 40;
// LPS_SETTER(height, height_m) };` it declares `ViewOptions& height(const double& v)`, which sets
// the field and returns the struct. The field must be declared before the setter.

#define LPS_SETTER(setter, field)              \
  auto& setter(const decltype(field)& value) { \
    field = value;                             \
    return *this;                              \
  }
