#include "sph/neighbours/periodic_search.hpp"

#include "sph/particles/parallel.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph {

PeriodicSearch::PeriodicSearch(std::unique_ptr<NeighbourSearch> inner, PeriodicBox box)
    : inner_(std::move(inner)), box_(box) {
  if (box.lx < 0.0 || box.ly < 0.0) throw std::invalid_argument("periodic search: negative periodic length");
}

void PeriodicSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  const double h_max = n ? *std::max_element(in.h.begin(), in.h.end()) : 0.0;
  const double reach = in.support * h_max;  // the largest pair cutoff
  for (const double length : {box_.lx, box_.ly})
    if (length > 0.0 && length <= 2.0 * reach)
      throw std::invalid_argument("periodic search: a periodic length of " + std::to_string(length) +
                                  " is not more than twice the largest cutoff " + std::to_string(reach));

  x_.assign(in.x.begin(), in.x.end());
  y_.assign(in.y.begin(), in.y.end());
  h_.assign(in.h.begin(), in.h.end());
  source_.clear();
  // Shift -1, 0 or +1 period along each axis: an image for every shift that brings the particle
  // within reach of the box (corners get the diagonal image as well).
  auto shifts = [&](double v, double origin, double length, int out_shifts[2]) {
    int count = 0;
    if (length > 0.0) {
      if (v < origin + reach) out_shifts[count++] = +1;
      if (v >= origin + length - reach) out_shifts[count++] = -1;
    }
    return count;
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    int sx[2], sy[2];
    const int nx = shifts(in.x[i], box_.x0, box_.lx, sx), ny = shifts(in.y[i], box_.y0, box_.ly, sy);
    for (int a = -1; a < nx; ++a)
      for (int b = -1; b < ny; ++b) {
        if (a < 0 && b < 0) continue;  // the particle itself
        x_.push_back(in.x[i] + (a < 0 ? 0.0 : sx[a] * box_.lx));
        y_.push_back(in.y[i] + (b < 0 ? 0.0 : sy[b] * box_.ly));
        h_.push_back(in.h[i]);
        source_.push_back(i);
      }
  }

  listed_.clear();  // the images' own lists are not needed
  if (!in.listed.empty()) {
    listed_.assign(in.listed.begin(), in.listed.end());
    listed_.resize(x_.size(), 0);
  }
  inner_->build(SearchInput{x_, y_, h_, in.support, listed_}, extended_);

  // The particles' lists, images mapped back to their particles and re-sorted.
  out.first.resize(n);
  out.count.resize(n);
  out.pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out.first[i] = out.pairs;
    out.count[i] = static_cast<std::uint32_t>(extended_.of(i).size());
    out.pairs += out.count[i];
  }
  out.indices.resize(out.pairs);
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* list = out.indices.data() + out.first[i];
    const auto found = extended_.of(i);
    bool has_images = false;
    for (std::size_t k = 0; k < found.size(); ++k) {
      has_images |= found[k] >= n;
      list[k] = found[k] < n ? found[k] : source_[found[k] - n];
    }
    if (has_images) std::sort(list, list + found.size());
  }
  out.count_pairs();
  out.listed.assign(in.listed.begin(), in.listed.end());

  order_.clear();
  for (const std::uint32_t k : inner_->search_order())
    if (k < n) order_.push_back(k);
}

}  // namespace sph
