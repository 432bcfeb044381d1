// Node types through the Registry (RegisterNode / CreateNode) and nodes in a
// SceneHost: a node type defined here, so the contract is tested apart from
// the plugin's keyModel node.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/node.h"
#include "keyanim/plugin/api/registry.h"

namespace keyanim::plugin {
namespace {

// sum = a + b.
class AdderNode : public Node {
 public:
  explicit AdderNode(const std::string& name) : Node("adder", name) {
    AddAttribute({"a", true, 1, "first"}, {1.0});
    AddAttribute({"b", true, 1, "second"});
    AddAttribute({"sum", false, 1, "a + b"});
    AttributeAffects("a", "sum");
    AttributeAffects("b", "sum");
  }
  static std::unique_ptr<Node> Create(const std::string& name) {
    return std::make_unique<AdderNode>(name);
  }

 protected:
  Status Compute(const std::string& output) override {
    SetOutputValue(output, {InputValue("a")[0] + InputValue("b")[0]});
    return Status::Ok();
  }
};

std::unique_ptr<Node> CreateNothing(const std::string&) { return nullptr; }

TEST(Registry, RegistersAndCreatesNodes) {
  Registry registry;
  registry.SetCurrentOwner("libA.so");
  ASSERT_TRUE(registry.RegisterNode({"adder", &AdderNode::Create, ""}).ok());
  ASSERT_TRUE(registry.RegisterNode({"broken", &CreateNothing, "libB.so"}).ok());
  registry.SetCurrentOwner("");
  EXPECT_EQ(registry.FindNode("adder")->owner, "libA.so");
  EXPECT_EQ(registry.NodeTypes(), (std::vector<std::string>{"adder", "broken"}));
  EXPECT_EQ(registry.RegisterNode({"adder", &AdderNode::Create, ""}).message(),
            "node type 'adder' is already registered by libA.so");
  EXPECT_EQ(registry.RegisterNode({"none", nullptr, ""}).message(),
            "node type 'none': no creator function");

  Result<std::unique_ptr<Node>> node = registry.CreateNode("adder", "add1");
  ASSERT_TRUE(node.ok()) << node.status().message();
  EXPECT_EQ((*node)->type_name(), "adder");
  EXPECT_EQ((*node)->name(), "add1");
  ASSERT_TRUE((*node)->SetInput("b", {4.0}).ok());
  Result<std::vector<double>> sum = (*node)->GetOutput("sum");
  ASSERT_TRUE(sum.ok()) << sum.status().message();
  EXPECT_EQ(*sum, std::vector<double>{5.0});

  node = registry.CreateNode("nope", "x");
  EXPECT_EQ(node.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(node.status().message(), "unknown node type 'nope'");
  node = registry.CreateNode("broken", "x");
  EXPECT_EQ(node.status().code(), StatusCode::kInternal);
  EXPECT_EQ(node.status().message(), "node type 'broken': creator returned no node for 'x'");

  registry.DeregisterOwner("libA.so");
  EXPECT_EQ(registry.NodeTypes(), std::vector<std::string>{"broken"});
  EXPECT_EQ(registry.DeregisterNode("adder").code(), StatusCode::kNotFound);
}

TEST(SceneHost, NodesByUniqueName) {
  SceneHost host;
  ASSERT_TRUE(host.AddNode(AdderNode::Create("n2")).ok());
  ASSERT_TRUE(host.AddNode(AdderNode::Create("n1")).ok());
  EXPECT_EQ(host.AddNode(AdderNode::Create("n1")).message(), "a node named 'n1' already exists");
  EXPECT_EQ(host.NodeNames(), (std::vector<std::string>{"n1", "n2"}));
  ASSERT_NE(host.FindNode("n2"), nullptr);
  EXPECT_EQ(host.FindNode("n2")->name(), "n2");
  EXPECT_EQ(host.RemoveNode("n2")->name(), "n2");
  EXPECT_TRUE(host.RemoveNode("n2") == nullptr);
  EXPECT_EQ(host.NodeNames(), std::vector<std::string>{"n1"});
}

}  // namespace
}  // namespace keyanim::plugin
