// An append-only sequence stored in fixed-size chunks, for the model's largest record lists
// (every use of a name in a converter-style mesh: millions of entries). A std::vector there
// doubles its capacity as it grows, so at the end up to half of it is unused, and each doubling
// briefly holds the old and the new copy: measured on a 1M-line mesh, the references alone
// took 58.7 MB for 31 MB of records and peaked at 88 MB. Chunks never move and never sit more
// than one chunk's worth unused; the first chunk grows like a vector, so small files stay small.
// Elements are addressed by index as in a vector. Once the first chunk is full nothing moves
// again: pointers to elements stay valid as the sequence grows.
#pragma once

#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

namespace mgf::model {

template <typename T, unsigned ChunkBits = 15>
class ChunkedVector {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << ChunkBits;

  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = const T*;
    using reference = const T&;

    const_iterator() = default;
    const_iterator(const ChunkedVector* v, std::size_t i) : v_(v), i_(i) {}
    reference operator*() const { return (*v_)[i_]; }
    pointer operator->() const { return &(*v_)[i_]; }
    reference operator[](difference_type n) const { return (*v_)[i_ + n]; }
    const_iterator& operator++() { return ++i_, *this; }
    const_iterator operator++(int) { return {v_, i_++}; }
    const_iterator& operator--() { return --i_, *this; }
    const_iterator operator--(int) { return {v_, i_--}; }
    const_iterator& operator+=(difference_type n) { return i_ += n, *this; }
    const_iterator& operator-=(difference_type n) { return i_ -= n, *this; }
    friend const_iterator operator+(const_iterator a, difference_type n) { return a += n; }
    friend const_iterator operator+(difference_type n, const_iterator a) { return a += n; }
    friend const_iterator operator-(const_iterator a, difference_type n) { return a -= n; }
    friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
      return static_cast<difference_type>(a.i_) - static_cast<difference_type>(b.i_);
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) {
      return a.i_ == b.i_;
    }
    friend auto operator<=>(const const_iterator& a, const const_iterator& b) {
      return a.i_ <=> b.i_;
    }

   private:
    const ChunkedVector* v_ = nullptr;
    std::size_t i_ = 0;
  };

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  // Index must be below size() (unchecked, as a vector's operator[]).
  const T& operator[](std::size_t i) const { return chunks_[i >> ChunkBits][i & (kChunk - 1)]; }
  T& operator[](std::size_t i) { return chunks_[i >> ChunkBits][i & (kChunk - 1)]; }
  const T& back() const { return (*this)[size_ - 1]; }

  void push_back(const T& value) {
    if (chunks_.empty() || chunks_.back().size() == kChunk) {
      chunks_.emplace_back();
      if (chunks_.size() > 1) chunks_.back().reserve(kChunk);
    }
    chunks_.back().push_back(value);
    ++size_;
  }

  void clear() {
    chunks_.clear();
    size_ = 0;
  }

  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

  // Bytes held, including the unused end of the last chunk.
  std::size_t memory_bytes() const {
    std::size_t bytes = chunks_.capacity() * sizeof(std::vector<T>);
    for (const auto& c : chunks_) bytes += c.capacity() * sizeof(T);
    return bytes;
  }

 private:
  std::vector<std::vector<T>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace mgf::model
