#include "agents/io/agent_yaml.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace brisa::agents {
namespace {

TEST(AgentYaml, ShippedPresetsLoad) {
  const AgentConfig ppo = load_agent_config("ppo_paper");
  EXPECT_EQ(ppo.algo, "ppo");
  EXPECT_EQ(ppo.net.pi, (std::vector<double>{32, 32}));
  EXPECT_EQ(ppo.net.activation, "relu");
  EXPECT_DOUBLE_EQ(ppo.ppo.ent_coef, 0.001);
  EXPECT_EQ(ppo.ppo.n_steps, 2048);  // SB3 default kept
  const AgentConfig sac = load_agent_config("sac_paper");
  EXPECT_EQ(sac.sac.batch_size, 64);
  EXPECT_DOUBLE_EQ(sac.sac.ent_coef, 0.001);
  for (const char* p : {"ppo_cartpole", "sac_pendulum"}) EXPECT_NO_THROW(load_agent_config(p)) << p;
}

TEST(AgentYaml, ErrorsNameTheLineKeyAndRule) {
  try {
    parse_agent_config("algo: ppo\nppo:\n  n_stepz: 5\n  gamma: 1.5\nnet: {activation: gelu}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("n_stepz"), std::string::npos) << m;
    EXPECT_NE(m.find("bad.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("gamma"), std::string::npos) << m;
    EXPECT_NE(m.find("tanh or relu"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_agent_config("algo: dqn\n", "x.yaml"), InputError);
  EXPECT_THROW(load_agent_config("no_such_preset"), InputError);
}

}  // namespace
}  // namespace brisa::agents
