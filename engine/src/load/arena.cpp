#include "load/arena.hpp"

#include <algorithm>
#include <cstdint>
#include <new>

namespace libero {

namespace {
// Bytes from p to the next multiple of align.
std::size_t padding(const char* p, std::size_t align) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  return (align - at % align) % align;
}
}  // namespace

Arena::~Arena() {
  while (chunks_) {
    Chunk* next = chunks_->next;
    ::operator delete(chunks_);
    chunks_ = next;
  }
}

void* Arena::allocate(std::size_t size, std::size_t align) {
  // The room is measured before aligning: a chunk that a large text filled to its last byte
  // has less room than the padding, and a pointer aligned past its end, subtracted from it,
  // made a negative room that passed as a huge one (a heap overflow the fuzzer found).
  if (!next_ || padding(next_, align) + size > static_cast<std::size_t>(end_ - next_))
    grow(size + align);
  char* p = next_ + padding(next_, align);
  next_ = p + size;
  return p;
}

void Arena::grow(std::size_t atLeast) {
  // A request bigger than a chunk (a node with hundreds of ports) gets a chunk of its own size.
  const std::size_t size = std::max(chunkSize_, sizeof(Chunk) + atLeast);
  chunkSize_ = std::min(chunkSize_ * 2, kLargestChunk);
  auto* chunk = static_cast<Chunk*>(::operator new(size));
  chunk->next = chunks_;
  chunks_ = chunk;
  next_ = reinterpret_cast<char*>(chunk) + sizeof(Chunk);
  end_ = reinterpret_cast<char*>(chunk) + size;
}

}  // namespace libero
