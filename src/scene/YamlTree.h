// A YAML document as a compact read-only tree, built from yaml-cpp's parser events.
//
// yaml-cpp's own tree (YAML::Load) spends most of a large scene's load building it and
// takes some 70 bytes per byte of input; this one keeps each node in 16 bytes (its
// scalar's text and its link from its parent included), takes the same input and the same first document, and answers the
// questions the scene loader asks of YAML::Node with the same meaning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jitstar::scene {

class YamlTree;

/** A node of a YamlTree (or none: a missing key or index). */
class YamlNode {
 public:
  YamlNode() = default;
  explicit operator bool() const { return tree_ != nullptr; }
  bool IsNull() const;
  bool IsScalar() const;
  bool IsSequence() const;
  bool IsMap() const;
  /** A scalar's text (empty for other nodes). */
  std::string Scalar() const;
  /** Items of a sequence, pairs of a map; 0 otherwise. */
  std::size_t size() const;
  /** Item i of a sequence; none for other nodes or out of range. */
  YamlNode operator[](std::size_t i) const;
  /** The value of the first pair of a map whose key is this scalar; none otherwise. */
  YamlNode operator[](const std::string& key) const;
  YamlNode operator[](const char* key) const { return (*this)[std::string(key)]; }
  /** Key and value of pair i of a map. */
  YamlNode key(std::size_t i) const;
  YamlNode value(std::size_t i) const;

 private:
  friend class YamlTree;
  YamlNode(const YamlTree* tree, std::uint32_t id) : tree_(tree), id_(id) {}
  const YamlTree* tree_{nullptr};
  std::uint32_t id_{0};
};

class YamlTree {
 public:
  /** Parses the first document of `text`; throws YAML::ParserException as YAML::Load
   *  does, and YamlTreeTooLarge beyond maxNodes nodes. */
  YamlTree(const std::string& text, std::size_t maxNodes);
  YamlTree(const YamlTree&) = delete;
  YamlTree& operator=(const YamlTree&) = delete;

  /** The document's root; a null node for a text without a document. */
  YamlNode root() const { return YamlNode(this, root_); }

  enum class Kind : std::uint8_t { Null, Scalar, Sequence, Map };
  struct Node {
    Kind kind{Kind::Null};
    /** Scalar: its text's offset in text_. Containers: first child in links_ (maps: key,
     *  value, key, ...). */
    std::uint32_t first{0};
    std::uint32_t count{0};  ///< scalar: its text's length; containers: children
  };

 private:
  friend class YamlNode;
  friend class YamlTreeBuilder;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> links_;
  std::string text_;  ///< the scalars' texts, one after another
  std::uint32_t root_{0};
};

/** A document of more nodes than a YamlTree may hold. */
struct YamlTreeTooLarge {
  std::size_t maxNodes;
};

}  // namespace jitstar::scene
