#include "learn/sac/twin_critic.hpp"

#include "core/error.hpp"

namespace pidail {

namespace {

std::vector<int32_t> critic_sizes(int32_t obs_dim, int32_t action_dim, const std::vector<int32_t>& hidden) {
    std::vector<int32_t> sizes{obs_dim + action_dim};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(1);
    return sizes;
}

}  // namespace

template <class T>
BasicTwinCritic<T>::BasicTwinCritic(int32_t obs_dim, int32_t action_dim, const std::vector<int32_t>& hidden,
                                    Activation activation)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      q_{BasicMlp<T>(critic_sizes(obs_dim, action_dim, hidden), activation),
         BasicMlp<T>(critic_sizes(obs_dim, action_dim, hidden), activation)} {}

template <class T>
void BasicTwinCritic<T>::initialise(Rng& rng) {
    for (BasicMlp<T>& q : q_) q.initialise(Init::torch_linear, rng, T(1));
}

template <class T>
void BasicTwinCritic<T>::forward(const Matrix& obs, const Matrix& actions) {
    if (obs.rows() != obs_dim_ || actions.rows() != action_dim_ || obs.cols() != actions.cols()) {
        fail(ErrorKind::internal, "twin critic: a batch of ", obs.rows(), " x ", obs.cols(), " observations and ",
             actions.rows(), " x ", actions.cols(), " actions");
    }
    input_.resize(obs_dim_ + action_dim_, obs.cols());
    input_.topRows(obs_dim_) = obs;
    input_.bottomRows(action_dim_) = actions;
    for (size_t k = 0; k < 2; ++k) values_[k] = &q_[k].forward(input_);
}

template <class T>
void BasicTwinCritic<T>::backward(const Matrix& d_q1, const Matrix& d_q2) {
    q_[0].backward(d_q1);
    q_[1].backward(d_q2);
}

template <class T>
void BasicTwinCritic<T>::action_gradient(const Matrix& d_q1, const Matrix& d_q2, Matrix& d_actions) {
    q_[0].backward_input(d_q1, d_input_);
    d_actions = d_input_.bottomRows(action_dim_);
    q_[1].backward_input(d_q2, d_input_);
    d_actions += d_input_.bottomRows(action_dim_);
}

template <class T>
void BasicTwinCritic<T>::copy_parameters_from(const BasicTwinCritic& other) {
    for (size_t k = 0; k < 2; ++k) q_[k].parameters() = other.q_[k].parameters();
}

template class BasicTwinCritic<float>;
template class BasicTwinCritic<double>;

}  // namespace pidail
