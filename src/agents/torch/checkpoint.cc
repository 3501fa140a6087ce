#include "agents/torch/checkpoint.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace brisa::agents {

void write_scalar(torch::serialize::OutputArchive& a, const std::string& key, double v) {
  a.write(key, torch::tensor({v}, torch::kDouble));
}

double read_scalar(torch::serialize::InputArchive& a, const std::string& key) {
  torch::Tensor t;
  a.read(key, t);
  return t.item<double>();
}

void write_snapshot(torch::serialize::OutputArchive& a, const TrainVecEnv::Snapshot& s) {
  std::vector<std::int64_t> episode(s.episode.begin(), s.episode.end()), lengths;
  std::vector<float> actions;
  for (const auto& v : s.actions) {
    lengths.push_back(static_cast<std::int64_t>(v.size()));
    actions.insert(actions.end(), v.begin(), v.end());
  }
  a.write("env.seed", torch::tensor({static_cast<std::int64_t>(s.seed)}, torch::kLong));
  a.write("env.episode", torch::tensor(episode, torch::kLong));
  a.write("env.action_lengths", torch::tensor(lengths, torch::kLong));
  a.write("env.actions", to_tensor(actions));
}

TrainVecEnv::Snapshot read_snapshot(torch::serialize::InputArchive& a) {
  torch::Tensor seed, episode, lengths, actions;
  a.read("env.seed", seed);
  a.read("env.episode", episode);
  a.read("env.action_lengths", lengths);
  a.read("env.actions", actions);
  TrainVecEnv::Snapshot s;
  s.seed = static_cast<std::uint64_t>(seed.item<std::int64_t>());
  std::vector<float> all;
  from_tensor(actions, all);
  std::size_t at = 0;
  for (std::int64_t i = 0; i < episode.numel(); ++i) {
    s.episode.push_back(static_cast<std::uint64_t>(episode[i].item<std::int64_t>()));
    const auto n = static_cast<std::size_t>(lengths[i].item<std::int64_t>());
    s.actions.emplace_back(all.begin() + static_cast<std::ptrdiff_t>(at), all.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  }
  return s;
}

void write_norm(torch::serialize::OutputArchive& a, const RunningNorm& n) {
  a.write("norm.mean", torch::tensor(n.mean, torch::kDouble));
  a.write("norm.var", torch::tensor(n.var, torch::kDouble));
  write_scalar(a, "norm.count", n.count);
}

void read_norm(torch::serialize::InputArchive& a, RunningNorm& n) {
  torch::Tensor mean, var;
  a.read("norm.mean", mean);
  a.read("norm.var", var);
  n.mean.assign(mean.data_ptr<double>(), mean.data_ptr<double>() + mean.numel());
  n.var.assign(var.data_ptr<double>(), var.data_ptr<double>() + var.numel());
  n.count = read_scalar(a, "norm.count");
}

void write_generator(torch::serialize::OutputArchive& a, const torch::Generator& g) {
  a.write("generator", g.get_state());
}

void read_generator(torch::serialize::InputArchive& a, torch::Generator& g) {
  torch::Tensor state;
  a.read("generator", state);
  g.set_state(state);
}

torch::Tensor to_tensor(const std::vector<float>& v) {
  return torch::from_blob(const_cast<float*>(v.data()), {static_cast<std::int64_t>(v.size())}, torch::kFloat).clone();
}

void from_tensor(const torch::Tensor& t, std::vector<float>& v) {
  const auto c = t.contiguous().to(torch::kFloat);
  v.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

void save_atomic(torch::serialize::OutputArchive& a, const std::string& path) {
  const std::string tmp = path + ".tmp";
  a.save_to(tmp);
  std::filesystem::rename(tmp, path);
}

void load_archive(torch::serialize::InputArchive& a, const std::string& path) {
  try {
    a.load_from(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot read checkpoint " + path + ": " + e.what_without_backtrace());
  }
}

}  // namespace brisa::agents
