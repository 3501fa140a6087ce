// PPO (Schulman et al. 2017, clipped surrogate objective) organised like
// Stable-Baselines3's PPO: collect n_steps x n_envs transitions with the
// stochastic policy, bootstrap time-limit truncations with gamma V(final
// obs), GAE(lambda), then n_epochs of minibatch updates of
//   L = -min(r A, clip(r, 1 - eps, 1 + eps) A) + vf_coef (R - V)^2 - ent_coef H,
// r = pi(a|s) / pi_old(a|s), with advantages normalised per minibatch and
// the gradient norm clipped (docs/agents.md).
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>

#include "agents/algorithm.h"
#include "agents/common/rollout_buffer.h"
#include "agents/common/running_norm.h"
#include "agents/torch/checkpoint.h"
#include "agents/torch/nets.h"
#include "agents/torch/regression.h"
#include "agents/torch/torchscript.h"

namespace brisa::agents {

namespace {

class Ppo final : public Algorithm {
 public:
  Ppo(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink)
      : c_(c.ppo),
        activation_(c.net.activation.empty() ? "tanh" : c.net.activation),
        env_(env),
        sink_(std::move(sink)),
        n_(env.num_envs()),
        od_(env.obs_dim()),
        ad_(env.action_space().dim()),
        buffer_(c.ppo.n_steps, n_, od_, ad_),
        obs_filter_(od_, c.normalize_observations),
        gen_(at::make_generator<at::CPUGeneratorImpl>(seed)),
        seed_(seed) {
    use_one_compute_thread();
    torch::manual_seed(seed);  // weight init
    net_ = ActorCritic(od_, env.action_space(), hidden_layers(c.net.pi, {64, 64}), hidden_layers(c.net.critic, {64, 64}),
                       activation_, c_.log_std_init);
    opt_ = std::make_unique<torch::optim::Adam>(net_->parameters(),
                                                torch::optim::AdamOptions(c_.learning_rate).eps(1e-5));
    raw_obs_.resize(static_cast<std::size_t>(n_ * od_));
    obs_.resize(raw_obs_.size());
    final_obs_.resize(raw_obs_.size());
    actions_.resize(static_cast<std::size_t>(n_ * ad_));
    clipped_.resize(actions_.size());
    rewards_.resize(static_cast<std::size_t>(n_));
    values_.resize(rewards_.size());
    final_values_.resize(rewards_.size());
    logp_.resize(rewards_.size());
    terminated_.resize(rewards_.size());
    truncated_.resize(rewards_.size());
    starts_.assign(rewards_.size(), 1);
    env_.reset(seed, raw_obs_.data());
    observe();
  }

  long timesteps() const override { return timesteps_; }

  Stats iterate(long total_steps) override {
    collect_rollout();
    // the schedule at the progress after the rollout (as SB3's learn()), held at
    // 0 when the last rollout runs past total_steps
    const double progress_left =
        std::max(0.0, 1.0 - static_cast<double>(timesteps_) / static_cast<double>(std::max(1L, total_steps)));
    const double frac = c_.linear_schedule ? progress_left : 1.0;
    for (auto& g : opt_->param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(c_.learning_rate * frac);
    return update(c_.clip_range * frac);
  }

  // Behaviour cloning (docs/training.md): DAgger rounds of labelled steps,
  // the actor's mean fitted to the teacher after each, the critic to the
  // discounted returns at the end. PPO's own optimiser is left untouched.
  WarmStartResult warm_start(Policy& teacher, const WarmStartConfig& w) override {
    if (net_->discrete) throw std::invalid_argument("warm start: continuous action spaces only");
    const auto t0 = std::chrono::steady_clock::now();
    TeacherRollout rollout(env_, teacher, w.action_noise, derive_seed(seed_, 0xb0c), c_.gamma, sink_);
    const FitOptions fit{w.epochs, w.batch_size, w.learning_rate};
    std::vector<torch::Tensor> actor = net_->pi_body->parameters(), critic = net_->vf_body->parameters();
    for (const auto& p : net_->action_net->parameters()) actor.push_back(p);
    for (const auto& p : net_->value_net->parameters()) critic.push_back(p);
    const ActFn student = [this](const float* obs, int n, float* a) { deterministic_actions(obs, n, a); };
    WarmStartResult r;
    int seen = 0;
    const auto inputs = [&] {  // the filtered observations so far (the normaliser learns from the new ones)
      const float* x = rollout.observations().data();
      const int rows = rollout.rows();
      if (obs_filter_.enabled()) obs_filter_.norm().update(x + static_cast<std::ptrdiff_t>(seen) * od_, rows - seen);
      seen = rows;
      std::vector<float> f(rollout.observations().size());
      obs_filter_.apply(x, rows, f.data());
      return torch::tensor(f).view({rows, od_});
    };
    torch::Tensor obs;
    for (int round = 0; round < w.rounds; ++round) {
      // Round k ends at (k + 1) / rounds of the steps, in whole vector steps.
      const long end = (static_cast<long>(w.steps) * (round + 1) / w.rounds + n_ - 1) / n_ * n_;
      if (end > rollout.steps())
        rollout.collect(end - rollout.steps(), raw_obs_.data(), starts_.data(), round == 0 ? ActFn{} : student);
      obs = inputs();
      const auto labels = torch::tensor(rollout.teacher_actions()).view({rollout.rows(), ad_});
      r.actor_mse = fit_mse(actor, [this](const torch::Tensor& o) { return net_->action_head(o); }, obs, labels, fit, gen_);
    }
    rollout.close_open_episodes();
    r.critic_mse = fit_mse(critic, [this](const torch::Tensor& o) { return net_->value(o); }, obs,
                           torch::tensor(rollout.returns()), fit, gen_);
    timesteps_ += rollout.steps();
    observe(/*update_norm=*/false);
    r.teacher_steps = rollout.steps();
    r.episodes = rollout.episodes();
    r.successes = rollout.successes();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  void save_checkpoint(const std::string& path) const override {
    torch::serialize::OutputArchive a, net, opt;
    net_->save(net);
    opt_->save(opt);
    a.write("net", net);
    a.write("optimizer", opt);
    write_scalar(a, "timesteps", static_cast<double>(timesteps_));
    write_scalar(a, "updates", static_cast<double>(updates_));
    write_norm(a, obs_filter_.norm());
    write_generator(a, gen_);
    write_snapshot(a, env_.snapshot());
    save_atomic(a, path);
  }

  void load_checkpoint(const std::string& path) override {
    torch::serialize::InputArchive a, net, opt;
    load_archive(a, path);
    a.read("net", net);
    a.read("optimizer", opt);
    net_->load(net);
    opt_->load(opt);
    timesteps_ = static_cast<long>(read_scalar(a, "timesteps"));
    updates_ = static_cast<long>(read_scalar(a, "updates"));
    read_norm(a, obs_filter_.norm());
    read_generator(a, gen_);
    env_.restore(read_snapshot(a), raw_obs_.data());
    // The next rollout's first observations start episodes only where the
    // restored env is at an episode's first step.
    const auto snap = env_.snapshot();
    for (int i = 0; i < n_; ++i) starts_[static_cast<std::size_t>(i)] = snap.actions[static_cast<std::size_t>(i)].empty();
    observe(/*update_norm=*/false);
  }

  void export_policy(const std::string& path, const std::string& env_id) const override {
    PolicyExport e;
    e.layers = linear_layers(net_->pi_body);
    e.layers.push_back(net_->action_net);
    e.activation = activation_;
    e.output = net_->discrete ? PolicyExport::Output::argmax : PolicyExport::Output::clip;
    e.low = env_.action_space().low;
    e.high = env_.action_space().high;
    e.norm = obs_filter_.exported();
    e.obs_dim = od_;
    e.act_dim = ad_;
    e.env_id = env_id;
    e.algo = "ppo";
    export_policy_torchscript(e, path);
  }

  void deterministic_actions(const float* obs, int n, float* actions) override {
    torch::NoGradGuard g;
    std::vector<float> x(static_cast<std::size_t>(n) * od_);
    obs_filter_.apply(obs, n, x.data());
    const auto head = net_->action_head(view_rows(x.data(), n, od_));
    if (net_->discrete) {
      copy_out(head.argmax(-1, true).to(torch::kFloat), actions);
      return;
    }
    const ActionSpace& space = env_.action_space();
    copy_out(torch::max(torch::min(head, torch::tensor(space.high)), torch::tensor(space.low)), actions);
  }

  double parameter_checksum() const override { return parameter_fingerprint(net_->parameters()); }

 private:
  // obs_ = normalised raw_obs_ (and the normaliser learns from it).
  void observe(bool update_norm = true) { obs_filter_.observe(raw_obs_.data(), n_, obs_.data(), update_norm); }

  void collect_rollout() {
    torch::NoGradGuard g;
    buffer_.clear();
    const ActionSpace& space = env_.action_space();
    while (!buffer_.full()) {
      const auto obs = view_rows(obs_.data(), n_, od_);
      const auto [a, logp] = net_->sample(obs, gen_);
      copy_out(a, actions_.data());
      copy_out(net_->value(obs), values_.data());
      copy_out(logp, logp_.data());
      clipped_ = actions_;
      if (!space.discrete)
        for (int i = 0; i < n_ * ad_; ++i)
          clipped_[static_cast<std::size_t>(i)] =
              std::clamp(actions_[static_cast<std::size_t>(i)], space.low[static_cast<std::size_t>(i % ad_)],
                         space.high[static_cast<std::size_t>(i % ad_)]);
      env_.step(clipped_.data(), raw_obs_.data(), rewards_.data(), terminated_.data(), truncated_.data(),
                final_obs_.data());
      timesteps_ += n_;
      for (const EpisodeEnd& e : env_.ended()) sink_(e);
      // Truncation bootstrap: r += gamma V(final obs) (SB3 collect_rollouts).
      if (std::any_of(truncated_.begin(), truncated_.end(), [](std::uint8_t t) { return t != 0; })) {
        obs_filter_.apply(final_obs_.data(), n_, final_obs_.data());
        copy_out(net_->value(view_rows(final_obs_.data(), n_, od_)), final_values_.data());
        bootstrap_truncated(rewards_.data(), truncated_.data(), final_values_.data(), n_, c_.gamma);
      }
      buffer_.add(obs_.data(), actions_.data(), rewards_.data(), starts_.data(), values_.data(), logp_.data());
      for (int i = 0; i < n_; ++i)
        starts_[static_cast<std::size_t>(i)] = terminated_[static_cast<std::size_t>(i)] || truncated_[static_cast<std::size_t>(i)];
      observe();
    }
    copy_out(net_->value(view_rows(obs_.data(), n_, od_)), values_.data());
    buffer_.compute_returns_and_advantage(values_.data(), starts_.data(), c_.gamma, c_.gae_lambda);
  }

  Stats update(double clip_range) {
    const int rows = buffer_.size();
    const auto obs = view_rows(buffer_.observations.data(), rows, od_);
    const auto act = view_rows(buffer_.actions.data(), rows, ad_);
    const auto old_logp = view_rows(buffer_.log_probs.data(), rows, 1).squeeze(-1);
    const auto adv_all = view_rows(buffer_.advantages.data(), rows, 1).squeeze(-1);
    const auto ret_all = view_rows(buffer_.returns.data(), rows, 1).squeeze(-1);
    double pg_sum = 0, vf_sum = 0, ent_sum = 0, kl_sum = 0, clip_sum = 0, loss_last = 0;
    int batches = 0;
    for (int epoch = 0; epoch < c_.n_epochs; ++epoch) {
      const auto perm = torch::randperm(rows, gen_, torch::kLong);
      for (int start = 0; start < rows; start += c_.batch_size) {
        const auto idx = perm.slice(0, start, std::min(rows, start + c_.batch_size));
        const auto [logp, entropy] = net_->evaluate(obs.index_select(0, idx), act.index_select(0, idx));
        const auto values = net_->value(obs.index_select(0, idx));
        auto adv = adv_all.index_select(0, idx);
        if (c_.normalize_advantage && idx.numel() > 1) adv = (adv - adv.mean()) / (adv.std() + 1e-8);
        const auto log_ratio = logp - old_logp.index_select(0, idx);
        const auto ratio = torch::exp(log_ratio);
        const auto pg_loss =
            -torch::min(adv * ratio, adv * torch::clamp(ratio, 1.0 - clip_range, 1.0 + clip_range)).mean();
        const auto vf_loss = torch::mse_loss(values, ret_all.index_select(0, idx));
        const auto ent_loss = -entropy.mean();
        const auto loss = pg_loss + c_.ent_coef * ent_loss + c_.vf_coef * vf_loss;
        opt_->zero_grad();
        loss.backward();
        torch::nn::utils::clip_grad_norm_(net_->parameters(), c_.max_grad_norm);
        opt_->step();
        torch::NoGradGuard g;
        pg_sum += pg_loss.item<double>();
        vf_sum += vf_loss.item<double>();
        ent_sum += ent_loss.item<double>();
        kl_sum += ((ratio - 1.0) - log_ratio).mean().item<double>();
        clip_sum += ((ratio - 1.0).abs() > clip_range).to(torch::kFloat).mean().item<double>();
        loss_last = loss.item<double>();
        ++batches;
      }
    }
    ++updates_;
    torch::NoGradGuard g;
    const auto var_ret = ret_all.var().item<double>();
    const auto ev = var_ret > 0 ? 1.0 - (ret_all - view_rows(buffer_.values.data(), rows, 1).squeeze(-1)).var().item<double>() / var_ret
                                : std::nan("");
    Stats s = {{"updates", static_cast<double>(updates_)},
               {"policy_gradient_loss", pg_sum / batches},
               {"value_loss", vf_sum / batches},
               {"entropy_loss", ent_sum / batches},
               {"approx_kl", kl_sum / batches},
               {"clip_fraction", clip_sum / batches},
               {"loss", loss_last},
               {"explained_variance", ev},
               {"learning_rate", opt_->param_groups().front().options().get_lr()},
               {"clip_range", clip_range}};
    if (!net_->discrete) s.push_back({"std", torch::exp(net_->log_std).mean().item<double>()});
    return s;
  }

  PpoConfig c_;
  std::string activation_;
  TrainVecEnv& env_;
  EpisodeSink sink_;
  int n_, od_, ad_;
  RolloutBuffer buffer_;
  ObservationFilter obs_filter_;
  torch::Generator gen_;
  std::uint64_t seed_;
  ActorCritic net_{nullptr};
  std::unique_ptr<torch::optim::Adam> opt_;
  std::vector<float> raw_obs_, obs_, final_obs_, final_values_, actions_, clipped_, rewards_, values_, logp_;
  std::vector<std::uint8_t> terminated_, truncated_, starts_;
  long timesteps_ = 0, updates_ = 0;
};

}  // namespace

std::unique_ptr<Algorithm> make_ppo(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink) {
  return std::make_unique<Ppo>(c, env, seed, std::move(sink));
}

}  // namespace brisa::agents
