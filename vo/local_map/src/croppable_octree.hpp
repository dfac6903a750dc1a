#pragma once
// An OcTree that can forget everything outside a box. OctoMap's own deleteNode leaves an emptied parent
// with its child array allocated and then deletes it, which its (asserting) library build aborts on; so the
// box's leaves are copied, at their own depth, into a fresh tree that then takes this one's place.
#include <octomap/OcTree.h>

namespace ravon::local_map {

class CroppableOcTree : public octomap::OcTree {
 public:
  using octomap::OcTree::OcTree;

  // Keeps the leaves whose centres lie in [low, high].
  void crop(const octomap::point3d& low, const octomap::point3d& high);

 private:
  void copy_leaf(const octomap::OcTreeKey& key, unsigned depth, float log_odds);
};

}  // namespace ravon::local_map
