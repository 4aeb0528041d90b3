#include "scene/YamlTree.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <sstream>

namespace jitstar::scene {

/** The parser's events into a YamlTree: each node is added when it starts (an anchor
 *  names it from then on), a container's children are kept on a stack until it ends,
 *  then stored together. */
class YamlTreeBuilder : public YAML::EventHandler {
 public:
  YamlTreeBuilder(YamlTree& tree, std::size_t maxNodes) : tree_(tree), maxNodes_(maxNodes) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override {
    child(add(YamlTree::Kind::Null, anchor));
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override {
    // The parser refuses an alias of an undefined anchor before this.
    child(anchor < anchors_.size() ? anchors_[anchor] : add(YamlTree::Kind::Null, 0));
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    const std::uint32_t id = add(YamlTree::Kind::Scalar, anchor);
    tree_.nodes_[id].first = static_cast<std::uint32_t>(tree_.text_.size());
    tree_.nodes_[id].count = static_cast<std::uint32_t>(value.size());
    tree_.text_ += value;
    child(id);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(add(YamlTree::Kind::Sequence, anchor));
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(add(YamlTree::Kind::Map, anchor));
  }
  void OnMapEnd() override { close(); }

  bool hasRoot() const { return hasRoot_; }

 private:
  std::uint32_t add(YamlTree::Kind kind, YAML::anchor_t anchor) {
    if (tree_.nodes_.size() >= maxNodes_) throw YamlTreeTooLarge{maxNodes_};
    const auto id = static_cast<std::uint32_t>(tree_.nodes_.size());
    YamlTree::Node node;
    node.kind = kind;
    tree_.nodes_.push_back(node);
    if (anchor != YAML::NullAnchor) {
      if (anchors_.size() <= anchor) anchors_.resize(anchor + 1, 0);
      anchors_[anchor] = id;
    }
    return id;
  }
  void child(std::uint32_t id) {
    if (open_.empty()) {
      if (!hasRoot_) tree_.root_ = id;
      hasRoot_ = true;
      return;
    }
    pending_.push_back(id);
  }
  void open(std::uint32_t id) {
    child(id);
    open_.push_back({id, pending_.size()});
  }
  void close() {
    const Open o = open_.back();
    open_.pop_back();
    YamlTree::Node& node = tree_.nodes_[o.id];
    node.first = static_cast<std::uint32_t>(tree_.links_.size());
    node.count = static_cast<std::uint32_t>(pending_.size() - o.begin);
    tree_.links_.insert(tree_.links_.end(), pending_.begin() + static_cast<std::ptrdiff_t>(o.begin),
                        pending_.end());
    pending_.resize(o.begin);
  }

  struct Open {
    std::uint32_t id;
    std::size_t begin;  ///< its first child in pending_
  };
  YamlTree& tree_;
  std::size_t maxNodes_;
  std::vector<Open> open_;
  std::vector<std::uint32_t> pending_;
  std::vector<std::uint32_t> anchors_;
  bool hasRoot_{false};
};

YamlTree::YamlTree(const std::string& text, std::size_t maxNodes) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  // Some 10 bytes of text a node, as scenes are written (fewer nodes: no harm).
  nodes_.reserve(std::min(maxNodes, text.size() / 10));
  links_.reserve(nodes_.capacity());
  YamlTreeBuilder builder(*this, maxNodes);
  // The first document only, as YAML::Load.
  parser.HandleNextDocument(builder);
  if (!builder.hasRoot()) {
    nodes_.clear();
    links_.clear();
    text_.clear();
    nodes_.push_back(Node{});
    root_ = 0;
  }
}

bool YamlNode::IsNull() const { return tree_ && tree_->nodes_[id_].kind == YamlTree::Kind::Null; }
bool YamlNode::IsScalar() const {
  return tree_ && tree_->nodes_[id_].kind == YamlTree::Kind::Scalar;
}
bool YamlNode::IsSequence() const {
  return tree_ && tree_->nodes_[id_].kind == YamlTree::Kind::Sequence;
}
bool YamlNode::IsMap() const { return tree_ && tree_->nodes_[id_].kind == YamlTree::Kind::Map; }

std::string YamlNode::Scalar() const {
  if (!IsScalar()) return {};
  const YamlTree::Node& n = tree_->nodes_[id_];
  return tree_->text_.substr(n.first, n.count);
}

std::size_t YamlNode::size() const {
  if (IsSequence()) return tree_->nodes_[id_].count;
  if (IsMap()) return tree_->nodes_[id_].count / 2;
  return 0;
}

YamlNode YamlNode::operator[](std::size_t i) const {
  if (!IsSequence() || i >= size()) return {};
  return YamlNode(tree_, tree_->links_[tree_->nodes_[id_].first + i]);
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!IsMap()) return {};
  const std::size_t pairs = size();
  for (std::size_t i = 0; i < pairs; ++i) {
    const YamlNode k = this->key(i);
    if (!k.IsScalar()) continue;
    const YamlTree::Node& n = tree_->nodes_[k.id_];
    if (n.count == key.size() && tree_->text_.compare(n.first, n.count, key) == 0) return value(i);
  }
  return {};
}

YamlNode YamlNode::key(std::size_t i) const {
  if (!IsMap() || i >= size()) return {};
  return YamlNode(tree_, tree_->links_[tree_->nodes_[id_].first + 2 * i]);
}

YamlNode YamlNode::value(std::size_t i) const {
  if (!IsMap() || i >= size()) return {};
  return YamlNode(tree_, tree_->links_[tree_->nodes_[id_].first + 2 * i + 1]);
}

}  // namespace jitstar::scene
