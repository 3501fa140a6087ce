#include "agents/io/agent_yaml.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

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
  const AgentConfig bc = load_agent_config("ppo_sailing_bc");
  EXPECT_EQ(bc.warm_start.teacher, "pid");
  EXPECT_TRUE(bc.warm_start.enabled());
  EXPECT_GT(bc.warm_start.steps, 0);
  EXPECT_FALSE(ppo.warm_start.enabled());  // none unless a preset asks
  for (const char* p : {"ppo_cartpole", "sac_pendulum", "ppo_sailing"}) EXPECT_NO_THROW(load_agent_config(p)) << p;
}

// Every key of a config (through its visit()), as "ppo.gamma" -> "0.99".
struct Flatten {
  std::map<std::string, std::string>& out;
  std::string prefix;
  template <class T, class... Rule> void operator()(const char* key, T& x, Rule&&...) {
    const std::string k = prefix + key;
    if constexpr (std::is_arithmetic_v<T>) {
      std::ostringstream v;
      v.precision(17);
      v << x;
      out[k] = v.str();
    } else if constexpr (std::is_same_v<T, std::string>) {
      out[k] = x;
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      std::string v;
      for (double d : x) v += std::to_string(d) + ",";
      out[k] = v;
    } else {
      Flatten sub{out, k + "."};
      visit(sub, x);
    }
  }
};
std::map<std::string, std::string> flatten(AgentConfig c) {
  std::map<std::string, std::string> out;
  Flatten f{out, ""};
  visit(f, c);
  return out;
}

TEST(AgentYaml, TheDiscountPresetsArePaperSettingsWithAnotherGamma) {
  const std::map<std::string, std::string> paper = flatten(load_agent_config("ppo_paper"));
  ASSERT_GT(paper.size(), 20u);  // the visitor reached the nested sections
  for (const auto& [name, gamma] : {std::pair{"ppo_paper_gamma995", 0.995}, std::pair{"ppo_paper_gamma999", 0.999}}) {
    const AgentConfig c = load_agent_config(name);
    EXPECT_DOUBLE_EQ(c.ppo.gamma, gamma) << name;
    std::map<std::string, std::string> keys = flatten(c);
    keys.erase("ppo.gamma");
    for (const auto& [k, v] : paper) {
      if (k == "ppo.gamma") continue;
      EXPECT_EQ(keys[k], v) << name << ": " << k;  // every other key as ppo_paper
    }
    EXPECT_EQ(keys.size(), paper.size() - 1) << name;
  }
}

TEST(AgentYaml, ThePaperPresetIsTheDefaultsButItsNetsAndEntropyCoefficient) {
  // paper §5.2.2: SB3 defaults except 2 x 32 ReLU actor and critic, ent_coef 0.001;
  // the built-in defaults are SB3's (config.h)
  const AgentConfig paper = load_agent_config("ppo_paper");
  EXPECT_EQ(paper.net.pi, (std::vector<double>{32, 32}));
  EXPECT_EQ(paper.net.critic, (std::vector<double>{32, 32}));
  EXPECT_EQ(paper.net.activation, "relu");
  EXPECT_DOUBLE_EQ(paper.ppo.ent_coef, 0.001);
  AgentConfig defaults;
  defaults.algo = "ppo";
  std::map<std::string, std::string> keys = flatten(paper);
  const std::map<std::string, std::string> base = flatten(defaults);
  ASSERT_EQ(keys.size(), base.size());
  std::vector<std::string> differ;
  for (const auto& [k, v] : base)
    if (keys[k] != v) differ.push_back(k);
  EXPECT_EQ(differ, (std::vector<std::string>{"net.activation", "net.critic", "net.pi", "ppo.ent_coef"}));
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
  const auto error = [](const std::string& text) {
    try {
      parse_agent_config(text, "ws.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("warm_start: {teacher: expert, steps: 10}\n").find("must be pid"), std::string::npos);
  EXPECT_NE(error("warm_start: {teacher: pid}\n").find("warm_start.steps"), std::string::npos);  // no steps
  EXPECT_NE(error("warm_start: {teacher: pid, steps: 3, rounds: 4}\n").find("at least warm_start.rounds"),
            std::string::npos);
  EXPECT_NE(error("warm_start: {teacher: pid, steps: 10, rounds: 0}\n").find("ws.yaml:1"), std::string::npos);
  EXPECT_NE(error("warm_start: {teacher: pid, steps: 10, action_noise: -1}\n").find("action_noise"), std::string::npos);
  EXPECT_NE(error("algo: sac\nwarm_start: {teacher: pid, steps: 10}\n").find("only PPO"), std::string::npos);
  EXPECT_NE(error("warm_start: {teacher: pid, steps: 10, epoch: 3}\n").find("epoch"), std::string::npos);
  EXPECT_EQ(error("algo: ppo\nwarm_start: {teacher: pid, steps: 10, rounds: 2}\n"), "");
  // a layer width is a whole number (16.7 was truncated to 16)
  EXPECT_NE(error("algo: ppo\nnet: {pi: [16.7]}\n").find("must be an integer in [1, 4096]"), std::string::npos)
      << error("algo: ppo\nnet: {pi: [16.7]}\n");
  EXPECT_NE(error("algo: ppo\nnet: {critic: [64, 0]}\n").find("net.critic[1]"), std::string::npos);
  EXPECT_EQ(error("algo: ppo\nnet: {pi: [16, 16], critic: [64.0]}\n"), "");
  EXPECT_THROW(load_agent_config("no_such_preset"), InputError);
}

}  // namespace
}  // namespace brisa::agents
