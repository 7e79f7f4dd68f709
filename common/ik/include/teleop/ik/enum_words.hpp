#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include "teleop/ik/param_range.hpp"
#include "teleop/words/enum_words.hpp"

namespace teleop::ik {

/// throwInvalidParam(key, ..., "one of w1, w2, ...") unless `value` is one of `table`'s (an enum
/// cast from a number that is none of them). Set-up only.
template <typename E, std::size_t N>
void requireOneOf(E value, const words::EnumWord<E> (&table)[N], std::string_view key) {
  if (words::isListed(value, table)) return;
  std::string listed;
  for (const words::EnumWord<E>& entry : table)
    listed += (listed.empty() ? "" : ", ") + std::string(entry.word);
  throwInvalidParam(key, static_cast<double>(static_cast<int>(value)), "one of " + listed);
}

}  // namespace teleop::ik
