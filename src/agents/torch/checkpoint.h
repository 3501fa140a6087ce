// Checkpoint pieces shared by the trainers: scalars, the envs' snapshot
// (episode indices + actions of the running episodes), the observation
// normaliser and the torch generator, in one torch archive written
// atomically (temp file + rename).
#pragma once

#include <torch/torch.h>

#include <string>

#include "agents/common/running_norm.h"
#include "agents/common/train_env.h"

namespace brisa::agents {

void write_scalar(torch::serialize::OutputArchive& a, const std::string& key, double v);
double read_scalar(torch::serialize::InputArchive& a, const std::string& key);

void write_snapshot(torch::serialize::OutputArchive& a, const TrainVecEnv::Snapshot& s);
TrainVecEnv::Snapshot read_snapshot(torch::serialize::InputArchive& a);

void write_norm(torch::serialize::OutputArchive& a, const RunningNorm& n);
void read_norm(torch::serialize::InputArchive& a, RunningNorm& n);

void write_generator(torch::serialize::OutputArchive& a, const torch::Generator& g);
void read_generator(torch::serialize::InputArchive& a, torch::Generator& g);

/// A float vector as a tensor (copy) and back.
torch::Tensor to_tensor(const std::vector<float>& v);
void from_tensor(const torch::Tensor& t, std::vector<float>& v);

/// archive -> path.tmp -> path.
void save_atomic(torch::serialize::OutputArchive& a, const std::string& path);
/// Throws std::runtime_error naming the file when it cannot be read.
void load_archive(torch::serialize::InputArchive& a, const std::string& path);

}  // namespace brisa::agents
