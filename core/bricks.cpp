#include "core/bricks.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "model/error.h"

namespace psplat {

namespace {

struct Splitter {
  std::span<const glm::dvec3> centres;
  std::vector<std::uint32_t> order;  // the indices, permuted so that each brick's are contiguous
  BrickSplit split;

  // Bricks [firstBrick, firstBrick + bricks) get order[begin, end) inside the box lo..hi.
  // Returns the child reference (a node index or -brick - 1).
  int build(std::size_t begin, std::size_t end, int firstBrick, int bricks, glm::dvec3 lo, glm::dvec3 hi,
            std::size_t total, int count) {
    if (bricks == 1) {
      Brick& b = split.bricks[std::size_t(firstBrick)];
      b.lo = lo;
      b.hi = hi;
      b.splats.assign(order.begin() + std::ptrdiff_t(begin), order.begin() + std::ptrdiff_t(end));
      std::sort(b.splats.begin(), b.splats.end());
      return -firstBrick - 1;
    }
    // Extent of this node's centres; cut the longest.
    glm::dvec3 mn(std::numeric_limits<double>::infinity()), mx(-std::numeric_limits<double>::infinity());
    for (std::size_t i = begin; i < end; ++i) {
      mn = glm::min(mn, centres[order[i]]);
      mx = glm::max(mx, centres[order[i]]);
    }
    const glm::dvec3 extent = mx - mn;
    int axis = 0;
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;
    // Brick b of `count` holds total/count splats, one more for the first total % count bricks,
    // so the low half's count is the sum of its bricks' shares.
    const int lowBricks = bricks / 2;
    auto share = [&](int b) { return total / std::size_t(count) + (std::size_t(b) < total % std::size_t(count) ? 1 : 0); };
    std::size_t lowCount = 0;
    for (int b = firstBrick; b < firstBrick + lowBricks; ++b) lowCount += share(b);
    const auto less = [&](std::uint32_t a, std::uint32_t b) {
      const double ca = centres[a][axis], cb = centres[b][axis];
      return ca < cb || (ca == cb && a < b);
    };
    const auto first = order.begin() + std::ptrdiff_t(begin);
    const auto mid = first + std::ptrdiff_t(lowCount);
    std::nth_element(first, mid, order.begin() + std::ptrdiff_t(end), less);
    double lowMax = -std::numeric_limits<double>::infinity();
    for (auto it = first; it != mid; ++it) lowMax = std::max(lowMax, centres[*it][axis]);
    const double highMin = centres[*std::min_element(mid, order.begin() + std::ptrdiff_t(end), less)][axis];
    const double plane = lowMax + (highMin - lowMax) * 0.5;

    const int node = int(split.nodes.size());
    split.nodes.push_back({axis, plane, 0, 0});
    glm::dvec3 lowHi = hi, highLo = lo;
    lowHi[axis] = plane;
    highLo[axis] = plane;
    const int low = build(begin, begin + lowCount, firstBrick, lowBricks, lo, lowHi, total, count);
    const int high = build(begin + lowCount, end, firstBrick + lowBricks, bricks - lowBricks, highLo, hi, total, count);
    split.nodes[std::size_t(node)].low = low;
    split.nodes[std::size_t(node)].high = high;
    return node;
  }
};

// lowFirst(node): whether the node's low side comes first.
template <class LowFirst>
void visit(const BrickSplit& split, int child, const LowFirst& lowFirst, std::vector<int>& out) {
  if (child < 0) {
    out.push_back(-child - 1);
    return;
  }
  const BrickSplit::Node& n = split.nodes[std::size_t(child)];
  const bool low = lowFirst(n);
  visit(split, low ? n.low : n.high, lowFirst, out);
  visit(split, low ? n.high : n.low, lowFirst, out);
}

template <class LowFirst>
std::vector<int> orderBy(const BrickSplit& split, const LowFirst& lowFirst) {
  std::vector<int> out;
  out.reserve(split.bricks.size());
  if (split.nodes.empty()) {
    if (!split.bricks.empty()) out.push_back(0);
    return out;
  }
  visit(split, 0, lowFirst, out);
  return out;
}

}  // namespace

BrickSplit splitBricks(std::span<const glm::dvec3> centres, int count) {
  if (count < 1) throw Error("cannot split the splats into " + std::to_string(count) + " bricks: the count must be at least 1");
  if (std::size_t(count) > centres.size())
    throw Error("cannot split " + std::to_string(centres.size()) + " splats into " + std::to_string(count) +
                " bricks: every brick (every rank) needs at least one splat; use at most " +
                std::to_string(centres.size()) + " ranks");
  Splitter s{centres, std::vector<std::uint32_t>(centres.size()), {}};
  std::iota(s.order.begin(), s.order.end(), 0u);
  s.split.bricks.resize(std::size_t(count));
  const double inf = std::numeric_limits<double>::infinity();
  s.build(0, centres.size(), 0, count, glm::dvec3(-inf), glm::dvec3(inf), centres.size(), count);
  return std::move(s.split);
}

BrickSplit splitBricks(std::span<const Splat> splats, int count) {
  std::vector<glm::dvec3> centres(splats.size());
  for (std::size_t i = 0; i < splats.size(); ++i) centres[i] = splats[i].position;
  return splitBricks(std::span<const glm::dvec3>(centres), count);
}

std::vector<int> brickOrder(const BrickSplit& split, const glm::dvec3& eye) {
  return orderBy(split, [&](const BrickSplit::Node& n) { return eye[n.axis] <= n.plane; });
}

std::vector<int> brickOrder(const BrickSplit& split, const Camera& camera) {
  if (camera.projection != Projection::Orthographic) return brickOrder(split, camera.eye);
  const glm::dvec3 d = camera.target - camera.eye;
  return orderBy(split, [&](const BrickSplit::Node& n) { return d[n.axis] >= 0.0; });
}

Scene sceneOfSplats(const Scene& scene, const std::vector<std::uint32_t>& indices) {
  Scene out;
  // Copy everything but the per-splat arrays, then those for the indices.
  {
    Scene copy = scene;
    copy.splats.clear();
    copy.shapes.clear();
    copy.sh.clear();
    out = std::move(copy);
  }
  out.splats.reserve(indices.size());
  for (std::uint32_t i : indices) out.splats.push_back(scene.splats[i]);
  if (!scene.shapes.empty()) {
    out.shapes.reserve(indices.size());
    for (std::uint32_t i : indices) out.shapes.push_back(scene.shapes[i]);
  }
  if (!scene.sh.empty() && !scene.splats.empty()) {
    const std::size_t per = scene.sh.size() / scene.splats.size();
    out.sh.reserve(indices.size() * per);
    for (std::uint32_t i : indices)
      out.sh.insert(out.sh.end(), scene.sh.begin() + std::ptrdiff_t(i * per), scene.sh.begin() + std::ptrdiff_t((i + 1) * per));
  }
  return out;
}

}  // namespace psplat
