#include "planner/motion/pair_hint.h"

#include <algorithm>

namespace attache::motion {

void PairHint::note(std::uint32_t pair) {
  int at = 0;
  while (at < size_ && pairs_[at] != pair) ++at;
  if (at == size_) {
    if (size_ < kCapacity) ++size_;
    at = size_ - 1;
  }
  // Shift the more recent ones back by one and put `pair` in front.
  for (int i = at; i > 0; --i) pairs_[i] = pairs_[i - 1];
  pairs_[0] = pair;
}

void PairHint::note_failure(const std::vector<double>& eta, double safety_distance) {
  const auto it = std::find_if(eta.begin(), eta.end(),
                               [safety_distance](double e) { return !(e > safety_distance); });
  if (it != eta.end()) note(static_cast<std::uint32_t>(it - eta.begin()));
}

int first_unclear(const EdgeCertifier& certifier, ClearanceQuery& query, const Eigen::VectorXd& q,
                  const PairHint& hint, CertifierStats& stats) {
  if (hint.empty()) return -1;
  query.set_configuration(q);
  for (int i = 0; i < hint.size(); ++i) {
    ++stats.pair_queries;
    if (query.closer_than(hint[i], certifier.safety_distance())) {
      ++stats.configurations;
      return static_cast<int>(hint[i]);
    }
  }
  return -1;
}

}  // namespace attache::motion
