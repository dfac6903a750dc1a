#include "croppable_octree.hpp"

#include <utility>

namespace ravon::local_map {

void CroppableOcTree::crop(const octomap::point3d& low, const octomap::point3d& high) {
  CroppableOcTree kept(getResolution());
  for (auto it = begin_leafs(), end = end_leafs(); it != end; ++it) {
    const octomap::point3d c = it.getCoordinate();
    if (c.x() < low.x() || c.y() < low.y() || c.z() < low.z() || c.x() > high.x() || c.y() > high.y() ||
        c.z() > high.z())
      continue;
    kept.copy_leaf(it.getKey(), it.getDepth(), it->getLogOdds());
  }
  kept.updateInnerOccupancy();
  kept.prune();
  std::swap(root, kept.root);
  std::swap(tree_size, kept.tree_size);
  size_changed = true;
  kept.size_changed = true;
}

void CroppableOcTree::copy_leaf(const octomap::OcTreeKey& key, unsigned depth, float log_odds) {
  if (root == nullptr) {
    root = new octomap::OcTreeNode();  // owned by the tree, which deletes it in clear()
    ++tree_size;
  }
  octomap::OcTreeNode* node = root;
  for (unsigned level = 0; level < depth; ++level) {
    const unsigned child = octomap::computeChildIdx(key, static_cast<int>(tree_depth - 1 - level));
    node = nodeChildExists(node, child) ? getNodeChild(node, child) : createNodeChild(node, child);
  }
  node->setLogOdds(log_odds);
}

}  // namespace ravon::local_map
