// An append-only sequence stored in fixed-size chunks, for the model's largest record lists
// (every use of a name in a converter-style mesh: millions of entries). A std::vector there
// doubles its capacity as it grows, so at the end up to half of it is unused, and each doubling
// briefly holds the old and the new copy: measured on a 1M-line mesh, the references alone
// took 58.7 MB for 31 MB of records and peaked at 88 MB. Chunks never move and never sit more
// than one chunk's worth unused; the first chunk grows like a vector, so small files stay small.
// The later chunks are one huge page each (HugeBlock), faulted in 2 MiB at a time: as 4 KiB
// pages from malloc, the 100 MB mesh's 17 MB of references cost 4,300 page faults, a sixteenth
// of the server's first analysis on a virtual machine where a fault costs ~14 us.
// Elements are addressed by index as in a vector. Once the first chunk is full nothing moves
// again: pointers to elements stay valid as the sequence grows. Elements must be trivially
// copyable and destructible (records, not owners).
#pragma once

#include <cstddef>
#include <iterator>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "grammar/model/huge_pages.hpp"

namespace mgf::model {

template <typename T, std::size_t ChunkBytes = kHugePageBytes>
class ChunkedVector {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);  // HugeBlock's operator new

 public:
  static constexpr std::size_t kChunk = ChunkBytes / sizeof(T);  // elements per chunk
  static_assert(kChunk > 0);

  ChunkedVector() = default;
  ChunkedVector(const ChunkedVector& o) {
    for (const T& x : o) push_back(x);
  }
  ChunkedVector& operator=(const ChunkedVector& o) {
    if (this != &o) *this = ChunkedVector(o);
    return *this;
  }
  // A moved vector keeps its buffer, so the chunk addresses stay right; the source is left empty.
  ChunkedVector(ChunkedVector&& o) noexcept
      : first_(std::move(o.first_)),
        blocks_(std::move(o.blocks_)),
        bases_(std::move(o.bases_)),
        spare_(std::move(o.spare_)),
        size_(std::exchange(o.size_, 0)) {
    o.clear();
  }
  ChunkedVector& operator=(ChunkedVector&& o) noexcept {
    if (this != &o) {
      first_ = std::move(o.first_);
      blocks_ = std::move(o.blocks_);
      bases_ = std::move(o.bases_);
      spare_ = std::move(o.spare_);
      size_ = std::exchange(o.size_, 0);
      o.clear();
    }
    return *this;
  }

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
  const T& operator[](std::size_t i) const { return bases_[i / kChunk][i % kChunk]; }
  T& operator[](std::size_t i) { return bases_[i / kChunk][i % kChunk]; }
  const T& back() const { return (*this)[size_ - 1]; }

  void push_back(const T& value) {
    if (size_ < kChunk) {
      // The first chunk's vector is never given more room than a chunk.
      if (first_.size() == first_.capacity() && first_.capacity() * 2 > kChunk)
        first_.reserve(kChunk);
      if (bases_.empty()) bases_.push_back(nullptr);  // before the element: nothing after throws
      first_.push_back(value);
      bases_[0] = first_.data();
    } else {
      const std::size_t offset = size_ % kChunk;
      if (offset == 0) {
        bases_.reserve(bases_.size() + 1);  // nothing below can fail once the block is had
        blocks_.reserve(blocks_.size() + 1);
        if (spare_.data())
          blocks_.push_back(std::move(spare_));
        else
          blocks_.emplace_back(ChunkBytes);
        bases_.push_back(static_cast<T*>(blocks_.back().data()));
      }
      ::new (static_cast<void*>(bases_.back() + offset)) T(value);
    }
    ++size_;
  }

  // Where the next chunk will be, allocating it now (but not touching it) if need be, so that
  // its pages can be faulted in ahead of the first element (page_warmer.hpp). Null while the
  // sequence is in its first chunk, which grows as a vector. Throws std::bad_alloc.
  const void* next_chunk() {
    if (size_ < kChunk) return nullptr;
    if (!spare_.data()) spare_ = HugeBlock(ChunkBytes);
    return spare_.data();
  }

  // Lets go of a chunk next_chunk() made that no element has reached.
  void release_spare() { spare_ = HugeBlock(); }

  void clear() {
    first_.clear();
    spare_ = HugeBlock();
    blocks_.clear();
    bases_.clear();
    size_ = 0;
  }

  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

  // Bytes held, including the unused end of the last chunk.
  std::size_t memory_bytes() const {
    return first_.capacity() * sizeof(T) + (blocks_.size() + (spare_.data() ? 1 : 0)) * ChunkBytes +
           blocks_.capacity() * sizeof(HugeBlock) + bases_.capacity() * sizeof(T*);
  }

 private:
  std::vector<T> first_;           // chunk 0
  std::vector<HugeBlock> blocks_;  // chunks 1, 2, ...
  std::vector<T*> bases_;          // where each chunk starts
  HugeBlock spare_;                // the next chunk, if next_chunk() made it already
  std::size_t size_ = 0;
};

}  // namespace mgf::model
