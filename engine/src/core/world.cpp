#include <libero/world.hpp>

namespace libero {

std::string_view toString(GameState s) {
  switch (s) {
    case GameState::Initial: return "initial";
    case GameState::Ready: return "ready";
    case GameState::Set: return "set";
    case GameState::Playing: return "playing";
    case GameState::Finished: return "finished";
  }
  return "?";
}

}  // namespace libero
