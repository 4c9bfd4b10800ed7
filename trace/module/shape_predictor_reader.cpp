// dlib's encodings (dlib/serialize.h, dlib/matrix/matrix.h, shape_predictor.h):
//   integer      one control byte, then up to sizeof(T) little-endian magnitude bytes. The
//                control byte's low nibble is the byte count; bit 0x80 means negative for
//                signed types (for unsigned types it makes the count invalid).
//   float        int64 mantissa, then int16 exponent: value = ldexp(float(mantissa), exponent),
//                with exponents 32000, 32001 and 32002+ meaning +inf, -inf and NaN.
//   std::vector  unsigned long element count, then the elements.
//   matrix       long rows, long columns (both negated in the current format), then the
//                elements in row-major order.
//   shape_predictor  int version (1), initial_shape, forests, anchor_idx, deltas.
#include "trace/module/shape_predictor_reader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace phonoscope::trace::detail {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "multi-byte loads assume little-endian");

// The smallest encodings, which bound element counts by the bytes left.
constexpr std::size_t kMinIntegerBytes = 2;
constexpr std::size_t kMinFloatBytes = 2 * kMinIntegerBytes;
constexpr std::size_t kMinSplitBytes = 2 * kMinIntegerBytes + kMinFloatBytes;
constexpr std::size_t kMinTreeBytes = 2 * kMinIntegerBytes;
constexpr std::size_t kMinMatrixBytes = 2 * kMinIntegerBytes;
constexpr std::size_t kMinPointBytes = 2 * kMinFloatBytes;

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw std::runtime_error(name + ": " + problem);
}

// std::ldexp(value, exponent), as dlib computes it, without a libm call when the result is
// a normal number: scaling by a power of two then only changes the exponent bits, exactly.
float scaleByPowerOfTwo(float value, int exponent) {
  static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4);
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const int scaled_exponent = int((bits >> 23) & 0xFF) + exponent;
  if (value == 0 || scaled_exponent < 1 || scaled_exponent > 254) return std::ldexp(value, exponent);
  bits = (bits & 0x807FFFFFu) | (std::uint32_t(scaled_exponent) << 23);
  std::memcpy(&value, &bits, sizeof bits);
  return value;
}

class DlibByteReader {
 public:
  DlibByteReader(const unsigned char* bytes, std::size_t size, const std::string& name)
      : begin_(bytes), next_(bytes), end_(bytes + size), name_(name) {}

  std::size_t remaining() const { return std::size_t(end_ - next_); }

  [[noreturn]] void fail(const std::string& problem) const {
    detail::fail(name_, problem + " at byte " + std::to_string(next_ - begin_));
  }

  template <class T>
  T readInteger() {
    static_assert(std::is_integral_v<T> && sizeof(T) <= 8);
    const unsigned control = readByte();
    const bool negative = std::is_signed_v<T> && (control & 0x80) != 0;
    const unsigned count = control & (std::is_signed_v<T> ? 0x0F : 0x8F);
    if (count == 0 || count > sizeof(T)) fail("invalid integer encoding");
    const std::uint64_t magnitude = readLittleEndian(count);
    // Wraps modulo 2^bits exactly as dlib's own shift-and-negate arithmetic does.
    using Unsigned = std::make_unsigned_t<T>;
    return T(Unsigned(negative ? 0 - magnitude : magnitude));
  }

  float readFloat() {
    // dlib falls back to a pre-2013 text format when any of these bits is set.
    if (remaining() > 0 && (*next_ & 0x70) != 0) fail("unsupported text-encoded float");
    const auto mantissa = readInteger<std::int64_t>();
    const auto exponent = readInteger<std::int16_t>();
    if (exponent < 32000) return scaleByPowerOfTwo(float(mantissa), exponent);
    if (exponent == 32000) return std::numeric_limits<float>::infinity();
    if (exponent == 32001) return -std::numeric_limits<float>::infinity();
    return std::numeric_limits<float>::quiet_NaN();
  }

  // A container's size, checked against the bytes left before anyone allocates it.
  std::size_t readCount(std::size_t min_element_bytes) {
    const auto count = readInteger<unsigned long>();
    if (count > remaining() / min_element_bytes)
      fail("element count " + std::to_string(count) + " exceeds the bytes left");
    return count;
  }

 private:
  // The next `count` (1 to 8) bytes as a little-endian number. Away from the end of the
  // bytes this is one unaligned load and a mask rather than a loop with a variable trip
  // count, which matters: most of the 16 million floats are 5-7 bytes long.
  std::uint64_t readLittleEndian(unsigned count) {
    if (remaining() < count) fail("truncated");
    std::uint64_t value = 0;
    if (remaining() >= sizeof value) {
      std::memcpy(&value, next_, sizeof value);
      value &= ~std::uint64_t{0} >> (64 - 8 * count);
    } else {
      for (unsigned i = count; i-- > 0;) value = (value << 8) | next_[i];
    }
    next_ += count;
    return value;
  }

  unsigned readByte() {
    if (next_ == end_) fail("truncated");
    return *next_++;
  }

  const unsigned char* begin_;
  const unsigned char* next_;
  const unsigned char* end_;
  const std::string& name_;
};

dlib::matrix<float, 0, 1> readColumnVector(DlibByteReader& in) {
  const auto rows = in.readInteger<long>();
  const auto columns = in.readInteger<long>();
  // The current format stores both dimensions negated, the old one both positive.
  const bool current = columns == -1 && rows <= 0;
  if (!current && !(columns == 1 && rows >= 0)) in.fail("matrix is not a column vector");
  const auto stored = std::uint64_t(rows);
  const std::uint64_t size = current ? 0 - stored : stored;
  if (size > in.remaining() / kMinFloatBytes) in.fail("matrix size exceeds the bytes left");
  dlib::matrix<float, 0, 1> column(static_cast<long>(size));
  for (long i = 0; i < column.size(); ++i) column(i) = in.readFloat();
  return column;
}

dlib::impl::regression_tree readTree(DlibByteReader& in) {
  dlib::impl::regression_tree tree;
  tree.splits.resize(in.readCount(kMinSplitBytes));
  for (auto& split : tree.splits) {
    split.idx1 = in.readInteger<unsigned long>();
    split.idx2 = in.readInteger<unsigned long>();
    split.thresh = in.readFloat();
  }
  tree.leaf_values.resize(in.readCount(kMinMatrixBytes));
  for (auto& leaf : tree.leaf_values) leaf = readColumnVector(in);
  return tree;
}

std::vector<std::vector<dlib::impl::regression_tree>> readForests(DlibByteReader& in) {
  std::vector<std::vector<dlib::impl::regression_tree>> forests(in.readCount(kMinIntegerBytes));
  for (auto& forest : forests) {
    forest.resize(in.readCount(kMinTreeBytes));
    for (auto& tree : forest) tree = readTree(in);
  }
  return forests;
}

std::vector<std::vector<unsigned long>> readAnchors(DlibByteReader& in) {
  std::vector<std::vector<unsigned long>> anchors(in.readCount(kMinIntegerBytes));
  for (auto& level : anchors) {
    level.resize(in.readCount(kMinIntegerBytes));
    for (auto& anchor : level) anchor = in.readInteger<unsigned long>();
  }
  return anchors;
}

std::vector<std::vector<dlib::vector<float, 2>>> readDeltas(DlibByteReader& in) {
  std::vector<std::vector<dlib::vector<float, 2>>> deltas(in.readCount(kMinIntegerBytes));
  for (auto& level : deltas) {
    level.resize(in.readCount(kMinPointBytes));
    for (auto& delta : level) {
      delta.x() = in.readFloat();
      delta.y() = in.readFloat();
    }
  }
  return deltas;
}

void validateTree(const dlib::impl::regression_tree& tree, long shape_size, std::size_t num_pixels,
                  const std::string& name) {
  const std::size_t num_leaves = tree.leaf_values.size();
  if (num_leaves != tree.splits.size() + 1 || (num_leaves & (num_leaves - 1)) != 0)
    fail(name, "regression tree is not complete");
  for (const auto& split : tree.splits)
    if (split.idx1 >= num_pixels || split.idx2 >= num_pixels)
      fail(name, "split refers to a feature pixel that does not exist");
  for (const auto& leaf : tree.leaf_values)
    if (leaf.size() != shape_size) fail(name, "leaf size differs from the shape size");
}

}  // namespace

void validateShapePredictorData(const ShapePredictorData& data, const std::string& name) {
  const long shape_size = data.initial_shape.size();
  if (shape_size == 0 || shape_size % 2 != 0) fail(name, "shape size is zero or odd");
  const std::size_t num_levels = data.forests.size();
  if (data.anchor_idx.size() != num_levels || data.deltas.size() != num_levels)
    fail(name, "cascade level counts differ");
  const auto num_parts = static_cast<unsigned long>(shape_size / 2);
  for (std::size_t level = 0; level < num_levels; ++level) {
    const std::size_t num_pixels = data.deltas[level].size();
    if (data.anchor_idx[level].size() != num_pixels) fail(name, "anchor/delta counts differ");
    for (unsigned long anchor : data.anchor_idx[level])
      if (anchor >= num_parts) fail(name, "anchor is not a point of the shape");
    for (const auto& tree : data.forests[level]) validateTree(tree, shape_size, num_pixels, name);
  }
}

ShapePredictorData parseDlibShapePredictor(const unsigned char* bytes, std::size_t size, const std::string& name) {
  DlibByteReader in(bytes, size, name);
  if (in.readInteger<int>() != 1) in.fail("not a dlib shape_predictor (version is not 1)");
  ShapePredictorData data;
  data.initial_shape = readColumnVector(in);
  data.forests = readForests(in);
  data.anchor_idx = readAnchors(in);
  data.deltas = readDeltas(in);
  if (in.remaining() != 0) in.fail("unexpected bytes after the shape predictor");
  validateShapePredictorData(data, name);
  return data;
}

}  // namespace phonoscope::trace::detail
