// PPO and SAC through the Algorithm interface: a checkpoint round-trip and
// resume gives the same next update, and the exported TorchScript policy
// acts like the trained actor's deterministic output.
#include "agents/algorithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/torch/checkpoint.h"
#include "agents/torch/torchscript.h"

namespace brisa::agents {
namespace {

AgentConfig small_config(const std::string& algo) {
  AgentConfig c;
  c.algo = algo;
  c.net.pi = {16, 16};
  c.net.critic = {16, 16};
  c.net.activation = "relu";
  c.ppo.n_steps = 64;
  c.ppo.batch_size = 32;
  c.ppo.n_epochs = 2;
  c.sac.batch_size = 32;
  c.sac.learning_starts = 50;
  c.sac.buffer_size = 5000;
  c.normalize_observations = true;
  return c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("brisa_test_" + name)).string();
}

std::unique_ptr<Algorithm> make(const std::string& algo, const AgentConfig& c, TrainVecEnv& env) {
  auto sink = [](const EpisodeEnd&) {};
  return algo == "ppo" ? make_ppo(c, env, 5, sink) : make_sac(c, env, 5, sink);
}

class ResumeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ResumeTest, ResumingFromACheckpointGivesTheSameNextUpdate) {
  const std::string algo = GetParam();
  const AgentConfig c = small_config(algo);
  const std::string ckpt = temp_path(algo + "_resume.pt");
  const long total = 100000;

  TrainVecEnv env_a(train_env_factory("Eboat63-v0"), 2, 2);
  auto a = make(algo, c, env_a);
  a->iterate(total);
  a->save_checkpoint(ckpt);
  a->iterate(total);
  const double after_two = a->parameter_checksum();

  TrainVecEnv env_b(train_env_factory("Eboat63-v0"), 2, 1);
  auto b = make(algo, c, env_b);
  EXPECT_NE(b->parameter_checksum(), after_two);
  b->load_checkpoint(ckpt);
  EXPECT_EQ(b->timesteps(), a->timesteps() - (a->timesteps() / 2));
  b->iterate(total);
  EXPECT_EQ(b->timesteps(), a->timesteps());
  EXPECT_EQ(b->parameter_checksum(), after_two);  // bit-identical
  std::filesystem::remove(ckpt);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, ResumeTest, ::testing::Values("ppo", "sac"));

// SAC keeps raw observations in its replay buffer and normalises a sampled
// batch with the statistics of that moment (as SB3's VecNormalize does):
// normalised ones (z-scores, clipped at 10) would leave the observation box.
TEST(Sac, TheReplayBufferHoldsRawObservations) {
  const AgentConfig c = small_config("sac");
  ASSERT_TRUE(c.normalize_observations);
  TrainVecEnv env(train_env_factory("Eboat63-v0"), 2, 1);
  auto a = make("sac", c, env);
  a->iterate(1000);
  const std::string ckpt = temp_path("sac_raw.pt");
  a->save_checkpoint(ckpt);
  torch::serialize::InputArchive in;
  load_archive(in, ckpt);
  for (const char* key : {"buffer.obs", "buffer.next_obs"}) {
    torch::Tensor t;
    in.read(key, t);
    ASSERT_GT(t.numel(), 1000);
    EXPECT_LE(t.abs().max().item<double>(), 1.0) << key;  // the task's observation box is [-1, 1]
  }
  std::filesystem::remove(ckpt);
}

// A full replay ring resumes only into one of the same size (a larger one
// would sample slots that were never written).
TEST(Sac, ResumingAFullBufferIntoAnotherSizeIsAnError) {
  AgentConfig c = small_config("sac");
  c.sac.buffer_size = 300;
  TrainVecEnv env(train_env_factory("Eboat63-v0"), 2, 1);
  auto a = make("sac", c, env);
  a->iterate(1000);  // 1000 transitions: the ring is full
  const std::string ckpt = temp_path("sac_full.pt");
  a->save_checkpoint(ckpt);
  // larger, and smaller (which said only "larger than buffer_size"): the size to use
  for (const int size : {600, 200}) {
    c.sac.buffer_size = size;
    TrainVecEnv env_b(train_env_factory("Eboat63-v0"), 2, 1);
    auto b = make("sac", c, env_b);
    try {
      b->load_checkpoint(ckpt);
      ADD_FAILURE() << "a full buffer of 300 loaded into one of " << size;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("resume with buffer_size 300"), std::string::npos) << e.what();
    }
  }
  c.sac.buffer_size = 300;
  TrainVecEnv env_c(train_env_factory("Eboat63-v0"), 2, 1);
  auto same = make("sac", c, env_c);
  EXPECT_NO_THROW(same->load_checkpoint(ckpt));
  std::filesystem::remove(ckpt);
}

TEST(Export, TorchScriptPolicyIsDeterministicAndInTheActionBox) {
  for (const std::string algo : {"ppo", "sac"}) {
    const AgentConfig c = small_config(algo);
    TrainVecEnv env(train_env_factory("Pendulum-v1"), 1, 1);
    auto a = make(algo, c, env);
    a->iterate(100000);
    const std::string path = temp_path(algo + "_policy.pt");
    a->export_policy(path, "Pendulum-v1");
    auto p = load_torchscript_policy(path, 3, 1);
    std::vector<float> obs = {1.0f, 0.0f, 0.5f, -1.0f, 0.0f, -7.0f, 0.0f, 1.0f, 20.0f}, act1(3), act2(3);
    p->act(obs.data(), 3, act1.data());
    a->deterministic_actions(obs.data(), 3, act2.data());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(act1[i], act2[i], 1e-6) << algo;
    for (float x : act1) {
      EXPECT_GE(x, -2.0f) << algo;
      EXPECT_LE(x, 2.0f) << algo;
    }
    EXPECT_THROW(load_torchscript_policy(path, 4, 1), std::runtime_error);
    EXPECT_THROW(load_torchscript_policy(path, 3, 2), std::runtime_error);
    std::filesystem::remove(path);
  }
  EXPECT_THROW(load_torchscript_policy("/nonexistent/policy.pt", 3, 1), std::runtime_error);
}

// Pendulum's torque from its state [cos, sin, angular velocity]: a smooth
// map, well inside the box [-2, 2].
struct DampingTeacher final : Policy {
  std::string name() const override { return "damping"; }
  void act(const float* obs, int n, float* a) override {
    for (int i = 0; i < n; ++i) a[i] = -0.2f * obs[3 * i + 2] + 0.5f * obs[3 * i + 1];
  }
};

TEST(WarmStart, PpoClonesTheTeacherAndCountsItsSteps) {
  AgentConfig c = small_config("ppo");
  WarmStartConfig w;
  w.teacher = "damping";
  w.steps = 6000;
  w.rounds = 2;
  w.action_noise = 0.3;
  w.epochs = 20;
  w.batch_size = 128;
  TrainVecEnv env(train_env_factory("Pendulum-v1"), 2, 1);
  auto a = make("ppo", c, env);
  DampingTeacher teacher;
  const WarmStartResult r = a->warm_start(teacher, w);
  EXPECT_EQ(r.teacher_steps, 6000);
  EXPECT_EQ(a->timesteps(), 6000);
  EXPECT_EQ(r.episodes, 30);  // 200-step episodes, 2 envs
  EXPECT_LT(r.actor_mse, 5e-3);
  EXPECT_GT(r.critic_mse, 0.0);
  // Unseen states: the deterministic actor acts like the teacher.
  std::vector<float> obs, want(50), got(50);
  for (int i = 0; i < 50; ++i) {
    const float th = -3.0f + 0.12f * i, w_dot = -2.0f + 0.08f * i;
    obs.insert(obs.end(), {std::cos(th), std::sin(th), w_dot});
  }
  teacher.act(obs.data(), 50, want.data());
  a->deterministic_actions(obs.data(), 50, got.data());
  for (int i = 0; i < 50; ++i) EXPECT_NEAR(got[i], want[i], 0.15) << i;
  a->iterate(100000);  // PPO goes on from there
  EXPECT_EQ(a->timesteps(), 6000 + 2 * 64);

  TrainVecEnv env_sac(train_env_factory("Pendulum-v1"), 1, 1);
  auto sac = make("sac", small_config("sac"), env_sac);
  EXPECT_THROW(sac->warm_start(teacher, w), std::invalid_argument);
}

// The PID's clone on Eboat62-v0 is the same on one env thread as on two (and
// so is PPO's next update), and the rounds end in whole vector steps: 5
// steps in 4 rounds of 2 envs take 6, not a vector step for every round.
TEST(WarmStart, ThePidsCloneDoesNotDependOnThreadsAndRoundsEndInWholeVectorSteps) {
  const AgentConfig c = small_config("ppo");
  WarmStartConfig w;
  w.teacher = "pid";
  w.steps = 400;
  w.rounds = 2;
  w.action_noise = 0.1;
  std::vector<double> sums;
  for (int threads : {1, 2}) {
    TrainVecEnv env(train_env_factory("Eboat62-v0"), 2, threads);
    auto a = make("ppo", c, env);
    EXPECT_EQ(a->warm_start(*make_teacher("pid", "Eboat62-v0", "", 2), w).teacher_steps, 400);
    sums.push_back(a->parameter_checksum());
    a->iterate(100000);
    sums.push_back(a->parameter_checksum());
  }
  EXPECT_EQ(sums[0], sums[2]);
  EXPECT_EQ(sums[1], sums[3]);

  w.steps = 5;
  w.rounds = 4;
  TrainVecEnv env(train_env_factory("Eboat62-v0"), 2, 1);
  auto a = make("ppo", c, env);
  EXPECT_EQ(a->warm_start(*make_teacher("pid", "Eboat62-v0", "", 2), w).teacher_steps, 6);
  EXPECT_EQ(a->timesteps(), 6);
}

}  // namespace
}  // namespace brisa::agents
