// The brick split of sort-last rendering (docs/distributed.md): a k-d split of the splat centres
// into N bricks balanced by count, each brick's splats, and the bricks' visibility order for an
// eye. The bricks partition space: each is a box whose outer faces are at infinity, so every
// point lies in exactly one (a point on a split plane goes to the side its ties were given).
// Pure C++, no MPI: psplat_mpi (app/mpi/) gives brick i to rank i.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <psplat/scene.h>

namespace psplat {

struct Brick {
  glm::dvec3 lo{0.0}, hi{0.0};          // the box [lo, hi); -inf / +inf on the outer faces
  std::vector<std::uint32_t> splats;    // indices into the split's input, ascending
};

struct BrickSplit {
  // An internal node of the k-d tree: splats with coordinate `axis` below `plane` (and ties the
  // split sent low) went to `low`, the rest to `high`. A child >= 0 is a node, < 0 the brick
  // -child - 1. nodes[0] is the root; a split into one brick has no node.
  struct Node {
    int axis = 0;
    double plane = 0.0;
    int low = 0, high = 0;
  };
  std::vector<Node> nodes;
  std::vector<Brick> bricks;
};

// Split `centres` into `count` bricks (any count >= 1, not only powers of two): at each node
// the bricks are halved (count/2 low, the rest high), the splats divided in proportion so that
// every brick holds floor(M/N) or ceil(M/N) of the M splats, along the longest extent of the
// node's centres, at the midpoint between the two sides' nearest centres. Equal coordinates at
// the cut are divided by index. Throws Error when count < 1 or count > the number of centres.
BrickSplit splitBricks(std::span<const glm::dvec3> centres, int count);
BrickSplit splitBricks(std::span<const Splat> splats, int count);

// The bricks front to back for an eye at `eye`: at each split plane the side the eye is on first
// (the low side for an eye on the plane). Any ray from the eye meets the bricks in this order.
std::vector<int> brickOrder(const BrickSplit& split, const glm::dvec3& eye);
// The bricks front to back for `camera`: a perspective camera's eye as above; an orthographic
// camera's rays all run along the view direction d, so at each plane the side d leaves first
// (low where d's component along the plane's axis is >= 0), whichever side of the plane a ray
// starts on (a ray that starts beyond the plane never meets the other side's splats in front of
// the eye plane).
std::vector<int> brickOrder(const BrickSplit& split, const Camera& camera);

// `scene` holding only the splats `indices` (in that order), with their shapes and view-dependent
// colour where the scene has them; everything else (camera, image, kernel, options) is kept.
Scene sceneOfSplats(const Scene& scene, const std::vector<std::uint32_t>& indices);

}  // namespace psplat
