#include "load/arena.hpp"

#include <algorithm>
#include <cstdint>
#include <new>

namespace libero {

namespace {
char* alignUp(char* p, std::size_t align) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  return p + ((align - at % align) % align);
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
  char* p = next_ ? alignUp(next_, align) : nullptr;
  if (!p || size > static_cast<std::size_t>(end_ - p)) {
    grow(size + align);
    p = alignUp(next_, align);
  }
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
