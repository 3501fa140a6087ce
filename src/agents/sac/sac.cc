// SAC (Haarnoja et al. 2018, with the learned temperature of "SAC
// algorithms and applications") organised like Stable-Baselines3's SAC:
// uniform random actions for the first learning_starts steps, then per
// train_freq steps gradient_steps updates of
//   alpha:  J = -log(alpha) (log pi(a|s) + H_target)           (if learned)
//   critic: y = r + gamma (1 - d) (min_j Q'_j(s', a') - alpha log pi(a'|s')),
//           J = 1/2 sum_j (Q_j(s, a) - y)^2
//   actor:  J = alpha log pi(a|s) - min_j Q_j(s, a),  a ~ pi (reparametrised)
// and a Polyak update of the target critics (tau). Actions live in [-1, 1]
// inside and are rescaled to the env's box (docs/agents.md).
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "agents/algorithm.h"
#include "agents/common/replay_buffer.h"
#include "agents/common/running_norm.h"
#include "agents/torch/checkpoint.h"
#include "agents/torch/nets.h"
#include "agents/torch/torchscript.h"

namespace brisa::agents {

namespace {

constexpr long kStepsPerRound = 1000;  // env steps between progress.csv rows

class Sac final : public Algorithm {
 public:
  Sac(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink)
      : c_(c.sac),
        activation_(c.net.activation.empty() ? "relu" : c.net.activation),
        env_(env),
        sink_(std::move(sink)),
        n_(env.num_envs()),
        od_(env.obs_dim()),
        ad_(env.action_space().dim()),
        buffer_(c.sac.buffer_size, od_, ad_),
        obs_filter_(od_, c.normalize_observations),
        gen_(at::make_generator<at::CPUGeneratorImpl>(seed)) {
    use_one_compute_thread();
    if (env.action_space().discrete) throw std::invalid_argument("SAC needs a continuous (Box) action space");
    torch::manual_seed(seed);
    const auto pi = hidden_layers(c.net.pi, {256, 256}), qf = hidden_layers(c.net.critic, {256, 256});
    actor_ = SquashedActor(od_, ad_, pi, activation_);
    for (int j = 0; j < 2; ++j) {
      q_.push_back(QNet(od_, ad_, qf, activation_));
      q_target_.push_back(QNet(od_, ad_, qf, activation_));
      copy_params(q_[j], q_target_[j], 1.0);
    }
    std::vector<torch::Tensor> q_params;
    for (auto& q : q_)
      for (auto& p : q->parameters()) q_params.push_back(p);
    actor_opt_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(c_.learning_rate));
    critic_opt_ = std::make_unique<torch::optim::Adam>(q_params, torch::optim::AdamOptions(c_.learning_rate));
    learn_alpha_ = !(c_.ent_coef > 0.0);
    log_alpha_ = torch::full({1}, std::log(learn_alpha_ ? c_.ent_coef_init : c_.ent_coef)).set_requires_grad(learn_alpha_);
    if (learn_alpha_)
      alpha_opt_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                        torch::optim::AdamOptions(c_.learning_rate));
    target_entropy_ = -static_cast<double>(ad_);
    const auto& space = env.action_space();
    low_ = space.low, high_ = space.high;
    raw_obs_.resize(static_cast<std::size_t>(n_ * od_));
    obs_.resize(raw_obs_.size());
    step_raw_.resize(raw_obs_.size());
    next_raw_.resize(raw_obs_.size());
    final_obs_.resize(raw_obs_.size());
    scaled_.resize(static_cast<std::size_t>(n_ * ad_));
    env_action_.resize(scaled_.size());
    rewards_.resize(static_cast<std::size_t>(n_));
    terminated_.resize(rewards_.size());
    truncated_.resize(rewards_.size());
    const auto b = static_cast<std::size_t>(c_.batch_size);
    b_obs_.resize(b * static_cast<std::size_t>(od_));
    b_next_.resize(b_obs_.size());
    b_act_.resize(b * static_cast<std::size_t>(ad_));
    b_rew_.resize(b);
    b_done_.resize(b);
    env_.reset(seed, raw_obs_.data());
    observe(raw_obs_, obs_, true);
  }

  long timesteps() const override { return timesteps_; }

  Stats iterate(long total_steps) override {
    const long end = std::min(total_steps, timesteps_ + kStepsPerRound);
    double actor_sum = 0, critic_sum = 0, alpha_sum = 0, q_sum = 0, ent_loss_sum = 0;
    int updates = 0;
    while (timesteps_ < end) {
      step_env();
      if (timesteps_ > c_.learning_starts && (steps_ % c_.train_freq) == 0)
        for (int g = 0; g < c_.gradient_steps; ++g) {
          const auto s = train_step();
          actor_sum += s[0], critic_sum += s[1], alpha_sum += s[2], q_sum += s[3], ent_loss_sum += s[4];
          ++updates;
        }
    }
    const double k = std::max(1, updates);
    Stats st = {{"updates", static_cast<double>(n_updates_)}, {"actor_loss", actor_sum / k},
                {"critic_loss", critic_sum / k}, {"ent_coef", alpha_sum / k}, {"q_mean", q_sum / k},
                {"learning_rate", c_.learning_rate}};
    if (learn_alpha_) st.push_back({"ent_coef_loss", ent_loss_sum / k});
    return st;
  }

  void save_checkpoint(const std::string& path) const override {
    torch::serialize::OutputArchive a;
    auto sub = [&](const std::string& key, const auto& saver) {
      torch::serialize::OutputArchive s;
      saver(s);
      a.write(key, s);
    };
    sub("actor", [&](auto& s) { actor_->save(s); });
    for (int j = 0; j < 2; ++j) {
      sub("q" + std::to_string(j), [&](auto& s) { q_[j]->save(s); });
      sub("q_target" + std::to_string(j), [&](auto& s) { q_target_[j]->save(s); });
    }
    sub("actor_opt", [&](auto& s) { actor_opt_->save(s); });
    sub("critic_opt", [&](auto& s) { critic_opt_->save(s); });
    if (alpha_opt_) sub("alpha_opt", [&](auto& s) { alpha_opt_->save(s); });
    a.write("log_alpha", log_alpha_.detach());
    write_scalar(a, "timesteps", static_cast<double>(timesteps_));
    write_scalar(a, "steps", static_cast<double>(steps_));
    write_scalar(a, "n_updates", static_cast<double>(n_updates_));
    write_scalar(a, "buffer.pos", buffer_.pos());
    write_scalar(a, "buffer.full", buffer_.is_full() ? 1.0 : 0.0);
    const auto rows = static_cast<std::size_t>(buffer_.size());
    auto head = [&](const std::vector<float>& v, std::size_t w) {
      return to_tensor(std::vector<float>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rows * w)));
    };
    a.write("buffer.obs", head(buffer_.observations, static_cast<std::size_t>(od_)));
    a.write("buffer.next_obs", head(buffer_.next_observations, static_cast<std::size_t>(od_)));
    a.write("buffer.actions", head(buffer_.actions, static_cast<std::size_t>(ad_)));
    a.write("buffer.rewards", head(buffer_.rewards, 1));
    a.write("buffer.dones", head(buffer_.dones, 1));
    write_norm(a, obs_filter_.norm());
    write_generator(a, gen_);
    write_snapshot(a, env_.snapshot());
    save_atomic(a, path);
  }

  void load_checkpoint(const std::string& path) override {
    torch::serialize::InputArchive a;
    load_archive(a, path);
    auto sub = [&](const std::string& key, const auto& loader) {
      torch::serialize::InputArchive s;
      a.read(key, s);
      loader(s);
    };
    sub("actor", [&](auto& s) { actor_->load(s); });
    for (int j = 0; j < 2; ++j) {
      sub("q" + std::to_string(j), [&](auto& s) { q_[j]->load(s); });
      sub("q_target" + std::to_string(j), [&](auto& s) { q_target_[j]->load(s); });
    }
    sub("actor_opt", [&](auto& s) { actor_opt_->load(s); });
    sub("critic_opt", [&](auto& s) { critic_opt_->load(s); });
    if (alpha_opt_) sub("alpha_opt", [&](auto& s) { alpha_opt_->load(s); });
    torch::Tensor la;
    a.read("log_alpha", la);
    {
      torch::NoGradGuard g;
      log_alpha_.copy_(la);
    }
    timesteps_ = static_cast<long>(read_scalar(a, "timesteps"));
    steps_ = static_cast<long>(read_scalar(a, "steps"));
    n_updates_ = static_cast<long>(read_scalar(a, "n_updates"));
    const auto read_floats = [&](const std::string& key) {
      torch::Tensor t;
      a.read(key, t);
      std::vector<float> v;
      from_tensor(t, v);
      return v;
    };
    const std::vector<float> rewards = read_floats("buffer.rewards");
    const auto rows = static_cast<long>(rewards.size());
    const bool full = read_scalar(a, "buffer.full") > 0.5;
    // a full ring of another size would sample slots never written (or drop
    // some); a smaller buffer cannot hold what was stored
    if ((full && rows != buffer_.capacity()) || rows > buffer_.capacity())
      throw std::runtime_error(path + ": the replay buffer " + (full ? "was full at " : "holds ") +
                               std::to_string(rows) + " transitions and buffer_size is now " +
                               std::to_string(buffer_.capacity()) + ": resume with buffer_size " +
                               (full ? "" : ">= ") + std::to_string(rows));
    auto fill = [&](const std::vector<float>& v, std::vector<float>& dst) {
      if (v.size() > dst.size()) throw std::runtime_error(path + ": replay buffer rows do not match buffer_size");
      std::copy(v.begin(), v.end(), dst.begin());
    };
    fill(read_floats("buffer.obs"), buffer_.observations);
    fill(read_floats("buffer.next_obs"), buffer_.next_observations);
    fill(read_floats("buffer.actions"), buffer_.actions);
    fill(rewards, buffer_.rewards);
    fill(read_floats("buffer.dones"), buffer_.dones);
    buffer_.set_position(static_cast<int>(read_scalar(a, "buffer.pos")), full);
    read_norm(a, obs_filter_.norm());
    read_generator(a, gen_);
    env_.restore(read_snapshot(a), raw_obs_.data());
    observe(raw_obs_, obs_, false);
  }

  void export_policy(const std::string& path, const std::string& env_id) const override {
    PolicyExport e;
    e.layers = linear_layers(actor_->body);
    e.layers.push_back(actor_->mu);
    e.activation = activation_;
    e.output = PolicyExport::Output::tanh_scale;
    e.low = low_;
    e.high = high_;
    e.norm = obs_filter_.exported();
    e.obs_dim = od_;
    e.act_dim = ad_;
    e.env_id = env_id;
    e.algo = "sac";
    export_policy_torchscript(e, path);
  }

  void deterministic_actions(const float* obs, int n, float* actions) override {
    torch::NoGradGuard g;
    std::vector<float> x(static_cast<std::size_t>(n) * od_);
    obs_filter_.apply(obs, n, x.data());
    const auto mean = actor_->mean_log_std(view_rows(x.data(), n, od_)).first;
    const auto low = torch::tensor(low_), high = torch::tensor(high_);
    copy_out(low + (torch::tanh(mean) + 1.0) * 0.5 * (high - low), actions);
  }

  double parameter_checksum() const override {
    auto params = actor_->parameters();
    for (const auto& q : q_)
      for (const auto& p : q->parameters()) params.push_back(p);
    return parameter_fingerprint(params);
  }

 private:
  void observe(const std::vector<float>& raw, std::vector<float>& out, bool update_norm) {
    obs_filter_.observe(raw.data(), n_, out.data(), update_norm);
  }

  void step_env() {
    if (timesteps_ < c_.learning_starts) {
      torch::NoGradGuard g;
      copy_out(torch::rand({n_, ad_}, gen_) * 2.0 - 1.0, scaled_.data());
    } else {
      torch::NoGradGuard g;
      copy_out(actor_->sample(view_rows(obs_.data(), n_, od_), gen_).first, scaled_.data());
    }
    for (int i = 0; i < n_ * ad_; ++i) {
      const auto k = static_cast<std::size_t>(i % ad_);
      env_action_[static_cast<std::size_t>(i)] = low_[k] + (scaled_[static_cast<std::size_t>(i)] + 1.0f) * 0.5f * (high_[k] - low_[k]);
    }
    step_raw_ = raw_obs_;  // the step's raw observation, for the buffer (same size: no allocation)
    env_.step(env_action_.data(), raw_obs_.data(), rewards_.data(), terminated_.data(), truncated_.data(),
              final_obs_.data());
    timesteps_ += n_;
    ++steps_;
    for (const EpisodeEnd& e : env_.ended()) sink_(e);
    // next obs of the transition: the final obs where an episode ended.
    next_raw_ = raw_obs_;  // same size: no allocation
    for (int i = 0; i < n_; ++i)
      if (terminated_[static_cast<std::size_t>(i)] || truncated_[static_cast<std::size_t>(i)])
        std::copy(final_obs_.begin() + i * od_, final_obs_.begin() + (i + 1) * od_, next_raw_.begin() + i * od_);
    // raw observations in the buffer, normalised when sampled (with the
    // statistics of that moment, as every other input of the update)
    for (int i = 0; i < n_; ++i)
      buffer_.add(step_raw_.data() + i * od_, scaled_.data() + i * ad_, rewards_[static_cast<std::size_t>(i)],
                  next_raw_.data() + i * od_, terminated_[static_cast<std::size_t>(i)] != 0);
    observe(raw_obs_, obs_, true);
  }

  // Returns {actor loss, critic loss, alpha, mean Q, alpha loss}.
  std::array<double, 5> train_step() {
    const auto idx = torch::randint(0, buffer_.size(), {c_.batch_size}, gen_, torch::kLong);
    buffer_.gather(idx.data_ptr<std::int64_t>(), c_.batch_size, b_obs_.data(), b_act_.data(), b_rew_.data(),
                   b_next_.data(), b_done_.data());
    obs_filter_.apply(b_obs_.data(), c_.batch_size, b_obs_.data());
    obs_filter_.apply(b_next_.data(), c_.batch_size, b_next_.data());
    const auto obs = view_rows(b_obs_.data(), c_.batch_size, od_);
    const auto next_obs = view_rows(b_next_.data(), c_.batch_size, od_);
    const auto act = view_rows(b_act_.data(), c_.batch_size, ad_);
    const auto rew = view_rows(b_rew_.data(), c_.batch_size, 1).squeeze(-1);
    const auto done = view_rows(b_done_.data(), c_.batch_size, 1).squeeze(-1);

    const auto [a_pi, logp] = actor_->sample(obs, gen_);
    double alpha_loss_v = 0.0;
    torch::Tensor alpha;
    if (learn_alpha_) {
      alpha = torch::exp(log_alpha_.detach());
      const auto alpha_loss = -(log_alpha_ * (logp + target_entropy_).detach()).mean();
      alpha_opt_->zero_grad();
      alpha_loss.backward();
      alpha_opt_->step();
      alpha_loss_v = alpha_loss.item<double>();
    } else {
      alpha = torch::exp(log_alpha_.detach());
    }

    torch::Tensor target;
    {
      torch::NoGradGuard g;
      const auto [a_next, logp_next] = actor_->sample(next_obs, gen_);
      const auto q_next = torch::min(q_target_[0]->forward(next_obs, a_next), q_target_[1]->forward(next_obs, a_next)) -
                          alpha * logp_next;
      target = rew + (1.0 - done) * c_.gamma * q_next;
    }
    const auto q0 = q_[0]->forward(obs, act), q1 = q_[1]->forward(obs, act);
    const auto critic_loss = 0.5 * (torch::mse_loss(q0, target) + torch::mse_loss(q1, target));
    critic_opt_->zero_grad();
    critic_loss.backward();
    critic_opt_->step();

    const auto q_pi = torch::min(q_[0]->forward(obs, a_pi), q_[1]->forward(obs, a_pi));
    const auto actor_loss = (alpha * logp - q_pi).mean();
    actor_opt_->zero_grad();
    actor_loss.backward();
    actor_opt_->step();

    ++n_updates_;
    if (n_updates_ % c_.target_update_interval == 0)
      for (int j = 0; j < 2; ++j) copy_params(q_[j], q_target_[j], c_.tau);
    torch::NoGradGuard g;
    return {actor_loss.item<double>(), critic_loss.item<double>(), alpha.item<double>(), q0.mean().item<double>(),
            alpha_loss_v};
  }

  // target = tau * source + (1 - tau) * target (Polyak averaging).
  static void copy_params(const QNet& src, QNet& dst, double tau) {
    torch::NoGradGuard g;
    const auto s = src->parameters();
    auto d = dst->parameters();
    for (std::size_t i = 0; i < s.size(); ++i) d[i].mul_(1.0 - tau).add_(s[i], tau);
  }

  SacConfig c_;
  std::string activation_;
  TrainVecEnv& env_;
  EpisodeSink sink_;
  int n_, od_, ad_;
  ReplayBuffer buffer_;
  ObservationFilter obs_filter_;
  torch::Generator gen_;
  SquashedActor actor_{nullptr};
  std::vector<QNet> q_, q_target_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_, alpha_opt_;
  torch::Tensor log_alpha_;
  bool learn_alpha_ = true;
  double target_entropy_ = 0.0;
  std::vector<float> low_, high_;
  std::vector<float> raw_obs_, obs_, step_raw_, next_raw_, final_obs_, scaled_, env_action_, rewards_;
  std::vector<std::uint8_t> terminated_, truncated_;
  std::vector<float> b_obs_, b_next_, b_act_, b_rew_, b_done_;
  long timesteps_ = 0, steps_ = 0, n_updates_ = 0;
};

}  // namespace

std::unique_ptr<Algorithm> make_sac(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink) {
  return std::make_unique<Sac>(c, env, seed, std::move(sink));
}

}  // namespace brisa::agents
