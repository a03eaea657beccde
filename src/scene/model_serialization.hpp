#pragma once
// A softgl::Model as bytes and back, for the isolated import (isolated_import.cpp): the
// child process that ran Assimp sends its answer through a pipe in this format.
//
// The parent must not trust these bytes (the child read a hostile file and may have been
// corrupted by it before it wrote them), so decoding checks every count against the bytes
// that are left before it allocates, every enum against its range and the texel count of
// every texture level against its size, and throws softgl::Error on the first mismatch: a
// truncated or garbled stream is an error, never a crash or a huge allocation.
//
// Layout (native byte order and float format: both ends are the same binary on one
// machine): the magic "SGLM", a u32 format version, a u8 answer kind, a u64 payload length,
// then the payload. Strings and arrays are a u64 element count followed by the elements.
#include <cstdint>
#include <string>
#include <string_view>

#include "softgl/mesh.hpp"

namespace softgl::scene {

inline constexpr std::uint32_t kModelStreamVersion = 1;

enum class AnswerKind : std::uint8_t {
  Model = 1,        // the payload is a Model
  Error = 2,        // the payload is a softgl::Error's message
  OutOfMemory = 3,  // the child ran out of memory (std::bad_alloc); no payload
};

struct ImportAnswer {
  AnswerKind kind = AnswerKind::Error;
  Model model;          // when kind is Model
  std::string message;  // when kind is Error
};

std::string encode_model_answer(const Model& model);
std::string encode_error_answer(std::string_view message);
std::string encode_out_of_memory_answer();

// Decodes a whole stream; throws softgl::Error saying what is wrong with it (the caller adds
// which file it was about). Bytes after the payload are an error too.
ImportAnswer decode_answer(std::string_view bytes);

}  // namespace softgl::scene
