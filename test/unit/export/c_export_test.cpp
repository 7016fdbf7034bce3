#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ppo_tracking/export/c_export.hpp"

namespace ppo_tracking {
namespace {

PolicyWeights smallPolicy() {
  const MlpShape actor = MlpShape::tanhHidden(3, {4}, 1, Activation::Relu);
  const MlpShape critic = MlpShape::tanhHidden(3, {4}, 1, Activation::NegativeRelu);
  PolicyWeights weights{ArgumentKind::Residual, 1,     {},
                        Mlp<float>(actor),      -1.0f, Mlp<float>(critic)};
  weights.actor.parameters().setConstant(0.25f);
  return weights;
}

TEST(CExport, DeclaresTheLayoutAndStatesItsStack) {
  const CExport exported = exportC(smallPolicy(), "my_policy", "test.weights");
  EXPECT_NE(exported.header.find("#define MY_POLICY_ARGUMENT \"RPPO1\""), std::string::npos);
  EXPECT_NE(exported.header.find("#define MY_POLICY_REFERENCE_VALUES 2"), std::string::npos);
  // argument (3), the buffers of layers 0 (4) and 1 (1) in floats, + 256
  EXPECT_NE(exported.header.find("#define MY_POLICY_STACK_BYTES 288"), std::string::npos);
  EXPECT_NE(exported.source.find("float my_policy_capacity_torque("), std::string::npos);
  // 0.25f as an exact hexadecimal literal
  EXPECT_NE(exported.source.find("0x1p-2f"), std::string::npos);
  EXPECT_NE(exported.source.find("argument[1] = (float)(reference[0] - input_speed);"),
            std::string::npos);
}

TEST(CExport, RefusesBadNamesAndNonFiniteParameters) {
  for (const char* bad : {"", "Policy", "9lives", "a-b", "a b"})
    EXPECT_THROW(exportC(smallPolicy(), bad, "x"), std::invalid_argument) << bad;
  PolicyWeights weights = smallPolicy();
  weights.actor.bias(1)[0] = std::numeric_limits<float>::quiet_NaN();
  try {
    exportC(weights, "p", "x");
    FAIL() << "a NaN bias was exported";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "actor layer 1 bias parameter 0 is not finite");
  }
}

}  // namespace
}  // namespace ppo_tracking
