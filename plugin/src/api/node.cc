#include "keyanim/plugin/api/node.h"

#include <cmath>

namespace keyanim::plugin {

const Attribute* Node::FindAttribute(const std::string& name) const {
  for (const Attribute& a : attributes_) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

Status Node::SetInput(const std::string& attribute, std::vector<double> value) {
  const Attribute* a = FindAttribute(attribute);
  if (a == nullptr) return NotFound(name_ + ": no attribute '" + attribute + "'");
  if (!a->is_input) return InvalidArgument(name_ + "." + attribute + " is an output");
  if (a->size > 0 && static_cast<int>(value.size()) != a->size) {
    return InvalidArgument(name_ + "." + attribute + " takes " + std::to_string(a->size) +
                           " values, got " + std::to_string(value.size()));
  }
  for (double v : value) {
    if (!std::isfinite(v)) return InvalidArgument(name_ + "." + attribute + ": non-finite value");
  }
  values_[attribute] = std::move(value);
  MarkInputChanged(attribute);
  return Status::Ok();
}

Result<std::vector<double>> Node::GetInput(const std::string& attribute) const {
  const Attribute* a = FindAttribute(attribute);
  if (a == nullptr) return NotFound(name_ + ": no attribute '" + attribute + "'");
  if (!a->is_input) return InvalidArgument(name_ + "." + attribute + " is an output");
  return InputValue(attribute);
}

Result<std::vector<double>> Node::GetOutput(const std::string& attribute) {
  const Attribute* a = FindAttribute(attribute);
  if (a == nullptr) return NotFound(name_ + ": no attribute '" + attribute + "'");
  if (a->is_input) return InvalidArgument(name_ + "." + attribute + " is an input");
  if (dirty_[attribute]) {
    KEYANIM_RETURN_IF_ERROR(Compute(attribute).WithContext(name_ + "." + attribute));
    // A Compute() that stored nothing still counts as clean: it ran.
    dirty_[attribute] = false;
  }
  return values_[attribute];
}

bool Node::IsDirty(const std::string& output) const {
  auto it = dirty_.find(output);
  return it != dirty_.end() && it->second;
}

void Node::AddAttribute(Attribute attribute, std::vector<double> initial_value) {
  if (initial_value.empty() && attribute.size > 0) initial_value.assign(attribute.size, 0.0);
  values_[attribute.name] = std::move(initial_value);
  // Outputs start dirty: nothing has computed them yet.
  if (!attribute.is_input) dirty_[attribute.name] = true;
  attributes_.push_back(std::move(attribute));
}

void Node::AttributeAffects(const std::string& input, const std::string& output) {
  std::vector<std::string>& outs = affects_[input];
  for (const std::string& o : outs) {
    if (o == output) return;
  }
  outs.push_back(output);
}

void Node::MarkInputChanged(const std::string& input) {
  auto it = affects_.find(input);
  if (it == affects_.end()) return;
  for (const std::string& output : it->second) dirty_[output] = true;
}

void Node::SetOutputValue(const std::string& output, std::vector<double> value) {
  values_[output] = std::move(value);
}

const std::vector<double>& Node::InputValue(const std::string& input) const {
  static const std::vector<double> kEmpty;
  auto it = values_.find(input);
  return it == values_.end() ? kEmpty : it->second;
}

}  // namespace keyanim::plugin
