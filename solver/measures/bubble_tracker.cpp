#include "solver/measures/bubble_tracker.hpp"

namespace bubblebed {

namespace {

// The index of the largest positive entry of overlap(fixed, k) over k
// accepted by `take`, or -1.
template <class Overlap, class Take>
int largest_overlap(int n, Overlap&& overlap, Take&& take) {
  int best = -1, cells = 0;
  for (int k = 0; k < n; ++k)
    if (take(k) && overlap(k) > cells) {
      cells = overlap(k);
      best = k;
    }
  return best;
}

}  // namespace

void BubbleTracker::update(const BubbleCensus& now, std::vector<TrackedBubble>& out) {
  const int n_old = static_cast<int>(regions_.size());
  n_now_ = static_cast<int>(now.regions.size());
  overlap_.assign(static_cast<std::size_t>(n_old) * n_now_, 0);
  if (labels_.size() == now.labels.size())
    for (std::size_t k = 0; k < labels_.size(); ++k)
      if (labels_[k] >= 0 && now.labels[k] >= 0) ++overlap_[labels_[k] * n_now_ + now.labels[k]];
  // heir_[b]: the old bubble the new region b overlaps most
  heir_.assign(n_now_, -1);
  for (int b = 0; b < n_now_; ++b)
    if (!now.regions[b].freeboard)
      heir_[b] = largest_overlap(
          n_old, [&](int a) { return overlap(a, b); }, [&](int a) { return ids_[a] >= 0; });
  // successor_[a]: of the regions that would inherit from a, the one sharing most
  successor_.assign(n_old, -1);
  for (int a = 0; a < n_old; ++a)
    successor_[a] = largest_overlap(
        n_now_, [&](int b) { return overlap(a, b); }, [&](int b) { return heir_[b] == a; });
  out.clear();
  for (int a = 0; a < n_old; ++a) {
    if (ids_[a] < 0 || successor_[a] >= 0) continue;
    BubbleEvent end = BubbleEvent::vanished;
    for (int b = 0; b < n_now_; ++b)
      if (overlap(a, b) > 0 && end != BubbleEvent::erupted)
        end = now.regions[b].freeboard ? BubbleEvent::erupted : BubbleEvent::merged;
    out.push_back({ids_[a], end, regions_[a]});
  }
  now_ids_.assign(n_now_, -1);
  for (int b = 0; b < n_now_; ++b) {
    if (now.regions[b].freeboard) continue;
    const int a = heir_[b];
    now_ids_[b] = a >= 0 && successor_[a] == b ? ids_[a] : next_id_++;
    out.push_back({now_ids_[b], BubbleEvent::present, now.regions[b]});
  }
  labels_ = now.labels;
  regions_ = now.regions;
  ids_ = now_ids_;
}

void BubbleTracker::resume(const BubbleCensus& census, const std::vector<long>& ids,
                           long next_id) {
  labels_ = census.labels;
  regions_ = census.regions;
  ids_.assign(regions_.size(), -1);
  for (std::size_t r = 0; r < regions_.size(); ++r)
    if (!regions_[r].freeboard) ids_[r] = ids[r];
  next_id_ = next_id;
}

}  // namespace bubblebed
