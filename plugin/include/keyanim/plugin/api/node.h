// A dependency-graph node in the shape of Maya's MPxNode: numeric input and
// output attributes, "affects" relations between them, and Compute(), which
// the node runs for a dirty output when somebody reads it. Setting an input
// marks dirty exactly the outputs it affects, so a read recomputes only what
// the changed input reaches.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "keyanim/base/status.h"

namespace keyanim::plugin {

struct Attribute {
  std::string name;
  bool is_input = true;
  int size = 1;  // number of doubles; 0 = variable (outputs sized by Compute)
  std::string help;
};

class Node {
 public:
  Node(std::string type_name, std::string name)
      : type_name_(std::move(type_name)), name_(std::move(name)) {}
  virtual ~Node() = default;
  const std::string& type_name() const { return type_name_; }
  const std::string& name() const { return name_; }
  const std::vector<Attribute>& attributes() const { return attributes_; }
  const Attribute* FindAttribute(const std::string& name) const;

  // Sets an input (value.size() must match a fixed size, every value finite)
  // and dirties the outputs it affects. Error: unknown or output attribute.
  Status SetInput(const std::string& attribute, std::vector<double> value);
  Result<std::vector<double>> GetInput(const std::string& attribute) const;
  // The output's value, computing it first when dirty.
  Result<std::vector<double>> GetOutput(const std::string& attribute);
  bool IsDirty(const std::string& output) const;

 protected:
  // MPxNode::compute(plug, data): compute `output` from the inputs and store
  // it with SetOutputValue(). Called only for dirty outputs.
  virtual Status Compute(const std::string& output) = 0;

  // Node type definition (the static initialize() of a Maya node), called
  // from the subclass constructor.
  void AddAttribute(Attribute attribute, std::vector<double> initial_value = {});
  void AttributeAffects(const std::string& input, const std::string& output);
  // For state that is not a numeric attribute (a key pose, the key set):
  // dirties the outputs `input` affects as if it had been set.
  void MarkInputChanged(const std::string& input);
  void SetOutputValue(const std::string& output, std::vector<double> value);
  const std::vector<double>& InputValue(const std::string& input) const;

 private:
  std::string type_name_, name_;
  std::vector<Attribute> attributes_;
  std::map<std::string, std::vector<double>> values_;
  std::map<std::string, std::vector<std::string>> affects_;
  std::map<std::string, bool> dirty_;
};

using NodeCreator = std::unique_ptr<Node> (*)(const std::string& name);

}  // namespace keyanim::plugin
