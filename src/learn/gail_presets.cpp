// imitation's GAIL settings by name. The sources (learners.md section 2.2
// of the shared reference, from HumanCompatibleAI/imitation at e5ef1880):
// - "default": AdversarialTrainer's defaults (n_disc_updates_per_round 2,
//   Adam lr 1e-3, the replay one rollout) on SB3's PPO defaults;
//   demo_batch_size, which imitation requires, is its scripts' 1024.
// - "docs_cartpole": docs/algorithms/gail.rst, for 8 copies of CartPole.
// - "hopper", "walker2d", "ant": scripts/config/tuned_hps/
//   gail_seals_*_best_hp_eval.json; "halfcheetah": the same for HalfCheetah
//   as learners.md lists it (three significant digits). Their rollout
//   (rl.batch_size) is over imitation's 8 copies, so n_steps is an eighth
//   of it; their 1e7 steps are kept as total_steps.
// What PPO here cannot match is in docs/learning.md: the policies' input
// RunningNorm becomes PPO's observation normalisation (clipped at 10,
// updated while collecting), and the reward's output RunningNorm is absent.
#include <cstring>

#include "core/error.hpp"
#include "learn/gail.hpp"

namespace pidail {

namespace {

// A tuned seals setting: the discriminator's and PPO's numbers as the file has them.
struct Tuned {
    int32_t demo_batch_size;
    int64_t gen_replay_buffer_capacity;
    int32_t n_disc_updates_per_round;
    int32_t rollout;  // rl.batch_size, over 8 copies
    int32_t batch_size;
    double learning_rate, gamma, gae_lambda, clip_range, ent_coef;
    int32_t n_epochs;
    double vf_coef, max_grad_norm;
    bool mlp64_relu;  // MlpPolicy pi/vf [64, 64] ReLU; else FeedForward32Policy
};

GailOptions tuned(const Tuned& t) {
    GailOptions o;
    o.demo_batch_size = t.demo_batch_size;
    o.gen_replay_buffer_capacity = t.gen_replay_buffer_capacity;
    o.n_disc_updates_per_round = t.n_disc_updates_per_round;
    o.reward_net.normalize_input = true;
    PpoOptions& p = o.ppo;
    p.total_steps = 10000000;
    p.n_steps = t.rollout / 8;
    p.batch_size = t.batch_size;
    p.learning_rate = t.learning_rate;
    p.gamma = t.gamma;
    p.gae_lambda = t.gae_lambda;
    p.clip_range = t.clip_range;
    p.ent_coef = t.ent_coef;
    p.n_epochs = t.n_epochs;
    p.vf_coef = t.vf_coef;
    p.max_grad_norm = t.max_grad_norm;
    p.normalize_observations = true;  // NormalizeFeaturesExtractor(RunningNorm)
    if (t.mlp64_relu) {
        p.policy_hidden = {64, 64};
        p.value_hidden = {64, 64};
        p.policy_activation = Activation::relu;
        p.value_activation = Activation::relu;
    } else {
        // FeedForward32Policy: net_arch [32, 32] (SB3 2.x builds separate
        // actor and critic of that shape), tanh.
        p.policy_hidden = {32, 32};
        p.value_hidden = {32, 32};
    }
    return o;
}

}  // namespace

const char* gail_preset_names() {
    return "default, docs_cartpole, hopper, walker2d, halfcheetah, ant";
}

GailOptions gail_preset(const std::string& name) {
    if (name == "default") return GailOptions{};
    if (name == "docs_cartpole") {
        GailOptions o;
        o.ppo.batch_size = 64;
        o.ppo.ent_coef = 0.0;
        o.ppo.learning_rate = 4e-4;
        o.ppo.gamma = 0.95;
        o.ppo.n_epochs = 5;
        o.ppo.total_steps = 800000;  // the example's "Train for 800_000 steps to match expert"
        o.reward_net.normalize_input = true;
        o.demo_batch_size = 1024;
        o.gen_replay_buffer_capacity = 512;
        o.n_disc_updates_per_round = 8;
        return o;
    }
    if (name == "hopper") {
        return tuned({128, 4096, 8, 4096, 512, 4.3984856156897565e-5, 0.995, 0.98, 0.1, 0.001255299425412744, 20,
                      0.20315938606555833, 0.9, true});
    }
    if (name == "walker2d") {
        return tuned({512, 16384, 16, 16384, 128, 1.943992487657563e-5, 0.98, 0.92, 0.4, 0.0007566389899529574, 20,
                      0.6167177795726859, 0.6, true});
    }
    if (name == "halfcheetah") {
        return tuned({8192, 512, 8, 4096, 64, 2.63e-4, 0.95, 0.95, 0.1, 4.0e-6, 5, 0.115, 0.8, false});
    }
    if (name == "ant") {
        return tuned({32, 16384, 8, 16384, 16, 2.428297806883194e-5, 0.995, 0.8, 0.3, 0.008871887607426377, 10,
                      0.4351450387648799, 0.9, false});
    }
    fail(ErrorKind::not_found, "no GAIL preset '", name, "'; the presets are ", gail_preset_names());
}

}  // namespace pidail
