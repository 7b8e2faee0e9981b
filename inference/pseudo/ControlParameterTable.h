#pragma once
// The control parameters by name, so that grid files, params files and CSV columns all use the
// field names of ControlParameters. Instance-head parameters come first.

#include <string>
#include <vector>

#include "inference/ControlParameters.h"

namespace lps::inference {

struct ControlParameterField {
  std::string name;
  bool integer = false;
  bool instance_head = false;  // changing it re-runs detection
  double min = 0, max = 0;     // allowed range, inclusive
  double (*get)(const ControlParameters&);
  void (*set)(ControlParameters&, double);
};

const std::vector<ControlParameterField>& controlParameterFields();
const ControlParameterField* findControlParameter(const std::string& name);

// Empty when `value` fits the field, else the reason ("must be an integer", ...).
std::string checkControlValue(const ControlParameterField& field, double value);

}  // namespace lps::inference
