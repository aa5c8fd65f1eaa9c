#include "homotopath/io/map_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>

#include "homotopath/parameter_table.hpp"
#include "homotopath/path_check.hpp"

namespace homotopath::io {

namespace {

// Ordered, so that written files keep a readable key order and the first
// unknown key reported is the first one in the file.
using Json = nlohmann::ordered_json;

// Written JSON puts a value on one line when it fits in this width.
constexpr std::size_t kLineWidth = 100;

std::string compose_what(const std::string& file, const std::string& field,
                         const std::string& message, int line, int column) {
  std::string what;
  if (!file.empty()) {
    what += file;
    if (line > 0) {
      what += ":" + std::to_string(line);
      if (column > 0) what += ":" + std::to_string(column);
    }
    what += ": ";
  }
  if (!field.empty()) what += field + ": ";
  return what + message;
}

std::string join_key(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

std::string join_index(const std::string& field, std::size_t index) {
  return field + "[" + std::to_string(index) + "]";
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string dump_compact(const Json& value);

// A short rendering of a JSON value for messages.
std::string describe(const Json& value) {
  const char* kind = value.is_string()    ? "a string"
                     : value.is_boolean() ? "a boolean"
                     : value.is_null()    ? "null"
                     : value.is_array()   ? "an array"
                     : value.is_object()  ? "an object"
                                          : "the number";
  std::string text =
      value.is_number_float() ? short_number(value.get<double>()) : dump_compact(value);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (value.is_null()) return kind;
  return std::string(kind) + " " + text;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Echoes what the user wrote, shortened: a message must not carry a huge argument.
std::string quoted_excerpt(const std::string& text) {
  constexpr std::size_t kMaxShown = 40;
  if (text.size() <= kMaxShown) return "'" + text + "'";
  return "'" + text.substr(0, kMaxShown - 3) + "...' (" + std::to_string(text.size()) + " bytes)";
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& allowed,
                                const std::string& what) {
  std::string message = "unknown " + what + " " + quoted_excerpt(key);
  std::string best;
  std::size_t best_distance = 3;  // suggest only near misses (typos)
  for (const std::string& candidate : allowed) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) best_distance = distance, best = candidate;
  }
  if (!best.empty()) return message + " (did you mean '" + best + "'?)";
  message += " (expected one of:";
  for (const std::string& candidate : allowed) message += " " + candidate;
  return message + ")";
}

// nlohmann's messages begin "[json.exception.parse_error.101] parse error at
// line 3, column 7: "; keep only what went wrong (we compute the position ourselves).
std::string bare_json_message(const std::string& what) {
  std::string message = what;
  const std::size_t bracket = message.find("] ");
  if (message.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
    message = message.substr(bracket + 2);
  if (message.rfind("parse error", 0) == 0) {
    const std::size_t colon = message.find(": ");
    if (colon != std::string::npos) message = message.substr(colon + 2);
  }
  // "; last read: '...'" quotes the lexer's buffer, which often begins well
  // before the error: the line and column say more.
  const std::string last_read = "; last read: '";
  const std::size_t quote_start = message.find(last_read);
  if (quote_start != std::string::npos) {
    const std::size_t quote_end = message.find("'; ", quote_start + last_read.size());
    message.erase(quote_start,
                  quote_end == std::string::npos ? std::string::npos : quote_end + 1 - quote_start);
  }
  return message;
}

// What one kind of document may hold (see homotopath::io::limits).
struct DocumentLimits {
  std::size_t max_string_bytes;  // after decoding; keys too
  std::size_t max_array_items;
  std::size_t max_values;  // every value of the document: bounds the memory it takes
};

// Every map value fits: an obstacle takes at most 10 values (object, type, centre
// and its two numbers, size and its two, angle, repulsion).
constexpr DocumentLimits kMapLimits{limits::max_map_string_bytes, limits::max_obstacles,
                                    12 * limits::max_obstacles};
// A path point takes 3 values (array, x, y) and its lambda 1; room for other fields.
constexpr DocumentLimits kResultLimits{limits::max_result_string_bytes, limits::max_path_points,
                                       5 * limits::max_path_points};

std::string byte_count_text(std::size_t bytes) {
  if (bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % 1024 == 0) return std::to_string(bytes / 1024) + " KiB";
  return std::to_string(bytes) + " bytes";
}

// The bytes of one input, read on demand and never more than limits::max_file_bytes
// of them, with the line and column of what was read. A token (a string or a
// number) longer than `max_token_bytes` ends the input early too, so that the JSON
// lexer, which gathers a whole token before it hands it on, never holds a long one.
class ByteSource {
 public:
  ByteSource(std::streambuf* buffer, std::size_t max_token_bytes)
      : buffer_(buffer), max_token_bytes_(max_token_bytes), chunk_(kChunkBytes) {}

  // The next byte, or EOF at the end or at a limit.
  int peek() {
    if (next_ < end_) return static_cast<unsigned char>(chunk_[next_]);
    return refill();
  }

  void advance() {
    if (peek() == EOF) return;
    const char ch = chunk_[next_++];
    if (ch == '\0' && !nul_position_) nul_position_ = position();
    ++read_;
    if (ch == '\n') {
      previous_line_start_ = line_start_;
      line_start_ = read_;
      ++line_;
    }
    track_token(ch);
  }

  // Where the first NUL byte was read (nlohmann's lexer takes it for the end of the input).
  const std::optional<std::pair<int, int>>& nul_position() const { return nul_position_; }
  bool over_file_limit() const { return over_file_limit_; }
  bool over_token_limit() const { return over_token_limit_; }
  bool over_gap_limit() const { return over_gap_limit_; }
  static constexpr std::size_t kMaxGapBytes = std::size_t{1} << 20;
  bool long_token_is_string() const { return in_string_; }

  // Line and column (1-based) of the byte at `offset`, which is on the current line or
  // the one before (JSON tokens hold no line breaks).
  std::pair<int, int> position_of(std::size_t offset) const {
    if (offset >= line_start_) return {line_, static_cast<int>(offset - line_start_) + 1};
    if (line_ > 1 && offset >= previous_line_start_)
      return {line_ - 1, static_cast<int>(offset - previous_line_start_) + 1};
    return {0, 0};
  }
  std::pair<int, int> position() const { return position_of(read_); }

 private:
  void track_token(char ch) {
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
      } else if (ch == '\\') {
        escaped_ = true;
      } else if (ch == '"') {
        in_string_ = false;
        token_bytes_ = 0;
        return;
      }
    } else if (ch == '"') {
      in_string_ = true;
      token_bytes_ = gap_bytes_ = 0;
      return;
    } else if (is_delimiter(ch)) {
      token_bytes_ = 0;
      // The lexer keeps every byte since the last value, and its messages quote them
      // nine bytes to a line break: a long stretch must end the input too.
      if (++gap_bytes_ > kMaxGapBytes) stop(over_gap_limit_);
      return;
    }
    gap_bytes_ = 0;
    if (++token_bytes_ > max_token_bytes_) stop(over_token_limit_);
  }

  void stop(bool& reason) {
    reason = stopped_ = true;
    end_ = next_;  // the rest of the chunk is not read
  }

  static bool is_delimiter(char ch) {
    switch (ch) {
      case ' ':
      case '\t':
      case '\r':
      case '\n':
      case '[':
      case ']':
      case '{':
      case '}':
      case ',':
      case ':': return true;
      default: return false;
    }
  }

  // Reads the next chunk, never past limits::max_file_bytes; EOF at the end, at the
  // file limit (one more byte exists) and after a token limit.
  int refill() {
    if (stopped_) return EOF;
    next_ = end_ = 0;
    const std::size_t allowed = limits::max_file_bytes - read_;
    if (allowed == 0) {
      if (buffer_->sgetc() != EOF) over_file_limit_ = true;
      stopped_ = true;
      return EOF;
    }
    const std::streamsize got =
        buffer_->sgetn(chunk_.data(), static_cast<std::streamsize>(std::min(kChunkBytes, allowed)));
    if (got <= 0) {
      stopped_ = true;
      return EOF;
    }
    end_ = static_cast<std::size_t>(got);
    return static_cast<unsigned char>(chunk_[0]);
  }

  std::streambuf* buffer_;
  std::size_t max_token_bytes_;
  static constexpr std::size_t kChunkBytes = std::size_t{1} << 16;
  std::vector<char> chunk_;         // on the heap: readers may run on small thread stacks
  std::size_t next_ = 0, end_ = 0;  // the unread bytes of chunk_
  std::size_t read_ = 0;
  std::size_t line_start_ = 0, previous_line_start_ = 0;
  int line_ = 1;
  std::size_t token_bytes_ = 0;
  bool in_string_ = false, escaped_ = false;
  std::size_t gap_bytes_ = 0;  // white space and punctuation since the last value
  bool stopped_ = false, over_file_limit_ = false, over_token_limit_ = false;
  bool over_gap_limit_ = false;
  std::optional<std::pair<int, int>> nul_position_;
};

// An input iterator over a ByteSource, for nlohmann's parser.
class ByteIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  explicit ByteIterator(ByteSource* source = nullptr) : source_(source) {}
  char operator*() const { return static_cast<char>(source_->peek()); }
  ByteIterator& operator++() {
    source_->advance();
    return *this;
  }
  bool operator==(const ByteIterator& other) const { return at_end() == other.at_end(); }
  bool operator!=(const ByteIterator& other) const { return !(*this == other); }

 private:
  bool at_end() const { return source_ == nullptr || source_->peek() == EOF; }
  ByteSource* source_;
};

// Builds the document from SAX events so that syntax errors (and number
// overflow, which nlohmann reports without a position otherwise) get a line and
// column and the field being read, duplicate keys are caught, and the limits hold.
class DocumentBuilder {
 public:
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit DocumentBuilder(const DocumentLimits& limits) : limits_(limits) {}

  bool null() { return add(nullptr); }
  bool boolean(bool value) { return add(value); }
  bool number_integer(Json::number_integer_t value) { return add(value); }
  bool number_unsigned(Json::number_unsigned_t value) { return add(value); }
  bool number_float(Json::number_float_t value, const string_t&) { return add(value); }
  bool string(string_t& value) {
    if (value.size() > limits_.max_string_bytes) return refuse_long_string(next_field());
    return add(value);
  }
  bool binary(binary_t& value) { return add(Json::binary(value)); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& name) {
    Frame& frame = frames_.back();
    if (name.size() > limits_.max_string_bytes) return refuse_long_string(frame.field);
    if (frame.container->contains(name)) {
      error_field_ = join_key(frame.field, name);
      error_message_ = "duplicate key '" + name + "'";
      return false;
    }
    frame.key = name;
    frame.key_pending = true;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::json::exception& e) {
    // The position counts the characters read, so the offending one is the
    // last; a number overflow (error 406) is found after the whole number.
    constexpr int kNumberOverflow = 406;
    const std::size_t back =
        e.id == kNumberOverflow ? std::max<std::size_t>(token.size(), 1) : std::size_t{1};
    error_offset_ = position >= back ? position - back : 0;
    error_offset_known_ = true;
    error_field_ = field_being_read();
    error_message_ = bare_json_message(e.what());
    return false;
  }

  // The value being read: a key was read but not its value, or an array item.
  std::string field_being_read() const {
    if (frames_.empty()) return "";
    const Frame& frame = frames_.back();
    return frame.container->is_array() || frame.key_pending ? next_field() : frame.field;
  }

  Json& document() { return document_; }
  bool error_offset_known() const { return error_offset_known_; }
  std::size_t error_offset() const { return error_offset_; }
  const std::string& error_field() const { return error_field_; }
  const std::string& error_message() const { return error_message_; }

 private:
  struct Frame {
    Json* container;
    std::string field;  // path of the container
    std::string key;    // objects: the key of the next value
    std::size_t count = 0;
    bool key_pending = false;  // objects: `key` was read, its value not yet
  };

  // Path of the value about to be added.
  std::string next_field() const {
    if (frames_.empty()) return "";
    const Frame& frame = frames_.back();
    return frame.container->is_object() ? join_key(frame.field, frame.key)
                                        : join_index(frame.field, frame.count);
  }

  bool refuse_long_string(const std::string& field) {
    error_field_ = field;
    error_message_ =
        "string longer than " + byte_count_text(limits_.max_string_bytes) + " (the limit)";
    return false;
  }

  // Adds a value; false (with the error set) beyond the limits.
  Json* insert(Json value) {
    if (++values_ > limits_.max_values) {
      error_field_ = next_field();
      error_message_ =
          "more than " + std::to_string(limits_.max_values) + " values in the file (the limit)";
      return nullptr;
    }
    if (frames_.empty()) {
      document_ = std::move(value);
      return &document_;
    }
    Frame& frame = frames_.back();
    if (frame.container->is_array() && frame.count >= limits_.max_array_items) {
      error_field_ = frame.field;
      error_message_ =
          "more than " + std::to_string(limits_.max_array_items) + " items (the limit)";
      return nullptr;
    }
    ++frame.count;
    frame.key_pending = false;
    if (frame.container->is_object()) {
      Json& slot = (*frame.container)[frame.key];
      slot = std::move(value);
      return &slot;
    }
    frame.container->push_back(std::move(value));
    return &frame.container->back();
  }

  bool add(Json value) { return insert(std::move(value)) != nullptr; }
  bool open(Json container) {
    std::string field = next_field();
    if (frames_.size() >= kMaxDepth) {  // maps need a few levels; this bounds time and memory
      error_field_ = field;
      error_message_ = "nested deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    // The parent is not modified while this child is open, so the pointer stays valid.
    Json* slot = insert(std::move(container));
    if (slot == nullptr) return false;
    frames_.push_back({slot, std::move(field), {}, 0, false});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  static constexpr std::size_t kMaxDepth = 64;

  DocumentLimits limits_;
  std::size_t values_ = 0;
  Json document_;
  std::vector<Frame> frames_;
  std::size_t error_offset_ = 0;
  bool error_offset_known_ = false;
  std::string error_field_, error_message_;
};

// Raw bytes of a string token whose decoded text may still be within `max_string_bytes`
// (an escape "\u0041" is six bytes for one).
std::size_t max_token_bytes(const DocumentLimits& document_limits) {
  return 6 * document_limits.max_string_bytes + 2;
}

// Parses one JSON document from `source` (which may have been read into already).
Json parse_json(ByteSource& source, const std::string& name,
                const DocumentLimits& document_limits) {
  DocumentBuilder builder(document_limits);
  bool ok = false;
  try {
    ok = Json::sax_parse(ByteIterator(&source), ByteIterator(), &builder);
  } catch (const nlohmann::json::exception& e) {
    throw MapError(name, "", bare_json_message(e.what()));
  }
  if (source.over_file_limit())
    throw MapError(
        name, "",
        "larger than " + byte_count_text(limits::max_file_bytes) + " (the limit for input files)");
  if (const auto& nul = source.nul_position())
    throw MapError(name, "", "a NUL byte: not a JSON text", nul->first, nul->second);
  if (source.over_gap_limit()) {
    const auto [line, column] = source.position();
    throw MapError(name, builder.field_being_read(),
                   "more than " + byte_count_text(ByteSource::kMaxGapBytes) +
                       " of white space and brackets without a value (the limit)",
                   line, column);
  }
  if (source.over_token_limit()) {
    const auto [line, column] = source.position();
    throw MapError(
        name, builder.field_being_read(),
        source.long_token_is_string()
            ? "string longer than " + byte_count_text(document_limits.max_string_bytes) +
                  " (the limit)"
            : "token longer than " + std::to_string(max_token_bytes(document_limits)) + " bytes",
        line, column);
  }
  if (ok) return std::move(builder.document());
  if (!builder.error_offset_known()) {  // duplicate key, nesting or a limit: the field
    const auto [line, column] = source.position();
    throw MapError(name, builder.error_field(), builder.error_message(), line, column);
  }
  const auto [line, column] = source.position_of(builder.error_offset());
  throw MapError(name, builder.error_field(), builder.error_message(), line, column);
}

Json parse_json_text(const std::string& text, const std::string& name,
                     const DocumentLimits& document_limits) {
  std::stringbuf buffer(text, std::ios::in);
  ByteSource source(&buffer, max_token_bytes(document_limits));
  return parse_json(source, name, document_limits);
}

// An input file, or standard input for "-". Directories are refused; anything else
// that opens (a pipe, /dev/stdin, a device) is read through a ByteSource, so
// at most limits::max_file_bytes of it.
class InputFile {
 public:
  explicit InputFile(const std::string& path) : path_(path) {
    if (path == "-") {
      buffer_ = std::cin.rdbuf();
      return;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw MapError(path, "", "cannot read: is a directory");
    const auto size = std::filesystem::is_regular_file(path, ec)
                          ? std::filesystem::file_size(path, ec)
                          : std::uintmax_t{0};
    if (!ec && size > limits::max_file_bytes)
      throw MapError(path, "",
                     "larger than " + byte_count_text(limits::max_file_bytes) +
                         " (the limit for input files)");
    file_.open(path, std::ios::binary);
    if (!file_) throw MapError(path, "", std::string("cannot open: ") + std::strerror(errno));
    buffer_ = file_.rdbuf();
  }

  std::streambuf* buffer() const { return buffer_; }
  // Name in messages.
  std::string name() const { return path_ == "-" ? std::string("<stdin>") : path_; }
  void check_read() const {
    if (file_.is_open() && file_.bad())
      throw MapError(name(), "", std::string("cannot read: ") + std::strerror(errno));
  }

 private:
  std::string path_;
  std::ifstream file_;
  std::streambuf* buffer_ = nullptr;
};

Json read_json_file(const std::string& path, const DocumentLimits& document_limits) {
  const InputFile file(path);
  ByteSource source(file.buffer(), max_token_bytes(document_limits));
  Json document = parse_json(source, file.name(), document_limits);
  file.check_read();
  return document;
}

// Typed access to the values of one document, with messages naming the field.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw MapError(source_, field, message);
  }

  const Json& object(const Json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, "expected an object, got " + describe(value));
    return value;
  }

  const Json& array(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array, got " + describe(value));
    return value;
  }

  const Json& required(const Json& object_value, const char* key, const std::string& field,
                       const std::string& hint = "") const {
    const auto it = object_value.find(key);
    if (it == object_value.end())
      fail(join_key(field, key), "missing" + (hint.empty() ? "" : " (" + hint + ")"));
    return *it;
  }

  const Json* optional(const Json& object_value, const char* key) const {
    const auto it = object_value.find(key);
    return it == object_value.end() ? nullptr : &*it;
  }

  void check_keys(const Json& object_value, const std::string& field,
                  const std::vector<std::string>& allowed, const std::string& what = "key") const {
    for (const auto& item : object_value.items()) {
      bool known = false;
      for (const std::string& name : allowed) known = known || item.key() == name;
      if (!known) fail(join_key(field, item.key()), unknown_key_message(item.key(), allowed, what));
    }
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number, got " + describe(value));
    const double number_value = value.get<double>();
    if (!std::isfinite(number_value)) fail(field, "expected a finite number");
    return number_value;
  }

  long long integer(const Json& value, const std::string& field, long long lowest,
                    long long highest) const {
    if (!value.is_number()) fail(field, "expected an integer, got " + describe(value));
    long long integer_value = 0;
    if (value.is_number_integer() && !value.is_number_unsigned()) {
      integer_value = value.get<long long>();
    } else if (value.is_number_unsigned()) {
      const auto unsigned_value = value.get<unsigned long long>();
      if (unsigned_value > static_cast<unsigned long long>(highest))
        fail(field, "integer out of range (at most " + std::to_string(highest) + ")");
      integer_value = static_cast<long long>(unsigned_value);
    } else {
      // 40.0 or 1e5 are integers written as floats: accept them, reject 2.5.
      const double float_value = value.get<double>();
      if (!std::isfinite(float_value) || std::floor(float_value) != float_value)
        fail(field, "expected an integer, got " + describe(value));
      if (float_value < static_cast<double>(lowest) || float_value > static_cast<double>(highest))
        fail(field, "integer out of range [" + std::to_string(lowest) + ", " +
                        std::to_string(highest) + "]");
      integer_value = static_cast<long long>(float_value);
    }
    if (integer_value < lowest || integer_value > highest)
      fail(field, "integer out of range [" + std::to_string(lowest) + ", " +
                      std::to_string(highest) + "]");
    return integer_value;
  }

  bool boolean(const Json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, "expected true or false, got " + describe(value));
    return value.get<bool>();
  }

  std::string text(const Json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, "expected a string, got " + describe(value));
    return value.get<std::string>();
  }

  // A coordinate, size or radius in world units: a number within limits::max_coordinate.
  double coordinate(const Json& value, const std::string& field) const {
    const double number_value = number(value, field);
    if (std::fabs(number_value) > limits::max_coordinate)
      fail(field, "magnitude above " + short_number(limits::max_coordinate) + " (the limit), got " +
                      short_number(number_value));
    return number_value;
  }

  Vec2d point(const Json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 2)
      fail(field, "expected [x, y] (an array of two numbers), got " + describe(value));
    return {coordinate(value[0], join_index(field, 0)), coordinate(value[1], join_index(field, 1))};
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// ---- planner keys: kPlannerKeys (parameter_table.hpp) for map files, --set and
// result files ---------------------------------------------------------------------

const std::vector<std::string>& planner_key_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> result;
    for (const PlannerKey& key : kPlannerKeys) result.emplace_back(key.name);
    return result;
  }();
  return names;
}

// "\"auto\" or \"paper\"": a choice key's choices for messages.
std::string quoted_choices(const PlannerKey& key) {
  std::string text;
  for (std::size_t i = 0; i < key.choice_count; ++i)
    text += std::string(i == 0                      ? ""
                        : i + 1 == key.choice_count ? " or "
                                                    : ", ") +
            "\"" + key.choices[i] + "\"";
  return text;
}

// Sets one planner key from a JSON value; `field` names it in messages.
void apply_planner_key(PlannerParameters& parameters, const std::string& name, const Json& value,
                       const Reader& reader, const std::string& field) {
  const PlannerKey* key = find_planner_key(name);
  if (key == nullptr)
    reader.fail(field, unknown_key_message(name, planner_key_names(), "planner key"));
  switch (key->kind) {
    case PlannerKeyKind::number: parameters.*key->number = reader.number(value, field); break;
    case PlannerKeyKind::integer:
      key->set_integer(parameters,
                       reader.integer(value, field, key->integer_lowest(), key->integer_highest()));
      break;
    case PlannerKeyKind::boolean: parameters.*key->boolean = reader.boolean(value, field); break;
    case PlannerKeyKind::choice: {
      const std::string choice = reader.text(value, field);
      if (!key->choose(parameters, choice)) {
        // "rectangle_model" is "rectangle model" in the message.
        std::string what = key->name;
        std::replace(what.begin(), what.end(), '_', ' ');
        reader.fail(
            field, "unknown " + what + " '" + choice + "' (expected " + quoted_choices(*key) + ")");
      }
      break;
    }
  }
}

// Map files keep eta = 0 ("the mode's default"); result files say which eta was used.
enum class EtaOutput { as_set, resolved };

Json planner_to_json(const PlannerParameters& parameters, EtaOutput eta_output) {
  Json planner = Json::object();
  for (const PlannerKey& key : kPlannerKeys) {
    Json& value = planner[key.name];
    switch (key.kind) {
      case PlannerKeyKind::number: value = parameters.*key.number; break;
      case PlannerKeyKind::integer:
        value = eta_output == EtaOutput::resolved && key.int_member == &PlannerParameters::eta
                    ? parameters.resolved_eta()
                    : key.integer_value(parameters);
        break;
      case PlannerKeyKind::boolean: value = parameters.*key.boolean; break;
      case PlannerKeyKind::choice: value = key.choice_name(parameters); break;
    }
  }
  return planner;
}

// ---- map files ------------------------------------------------------------

const std::vector<std::string> kMapKeys = {"name",   "start",     "goal",   "robot_radius",
                                           "bounds", "obstacles", "planner"};
const std::vector<std::string> kCircleKeys = {"type", "center", "radius", "repulsion"};
const std::vector<std::string> kRectangleKeys = {"type", "center", "size", "angle_deg",
                                                 "repulsion"};

Obstacle read_obstacle(const Json& value, const std::string& field, const Reader& reader) {
  reader.object(value, field);
  const std::string type =
      reader.text(reader.required(value, "type", field, "\"circle\" or \"rectangle\""),
                  join_key(field, "type"));
  Obstacle obstacle;
  if (type == "circle") {
    reader.check_keys(value, field, kCircleKeys, "circle key");
    obstacle.shape = ObstacleShape::circle;
    obstacle.radius =
        reader.coordinate(reader.required(value, "radius", field), join_key(field, "radius"));
  } else if (type == "rectangle") {
    reader.check_keys(value, field, kRectangleKeys, "rectangle key");
    obstacle.shape = ObstacleShape::rectangle;
    obstacle.size = reader.point(reader.required(value, "size", field, "[width, height]"),
                                 join_key(field, "size"));
    if (const Json* angle = reader.optional(value, "angle_deg"))
      obstacle.angle_deg = reader.number(*angle, join_key(field, "angle_deg"));
  } else {
    reader.fail(join_key(field, "type"),
                "unknown obstacle type '" + type + "' (expected \"circle\" or \"rectangle\")");
  }
  obstacle.center =
      reader.point(reader.required(value, "center", field), join_key(field, "center"));
  if (const Json* repulsion = reader.optional(value, "repulsion"))
    obstacle.repulsion = reader.number(*repulsion, join_key(field, "repulsion"));
  return obstacle;
}

void read_planner(const Json& value, PlannerParameters& parameters, const Reader& reader) {
  reader.object(value, "planner");
  reader.check_keys(value, "planner", planner_key_names(), "planner key");
  for (const auto& item : value.items())
    apply_planner_key(parameters, item.key(), item.value(), reader,
                      join_key("planner", item.key()));
}

// `overrides`: a start or goal given there may be missing from the map (a map written by
// `homotopath import-grid` without a query serves many).
MapFile read_map_document(const Json& document, const Reader& reader,
                          const MapOverrides& overrides) {
  reader.object(document, "");
  reader.check_keys(document, "", kMapKeys);
  MapFile map;
  Problem& problem = map.problem;
  if (const Json* name = reader.optional(document, "name"))
    problem.name = reader.text(*name, "name");
  const auto query_point = [&](const char* key, bool overridden, const char* hint) {
    if (overridden && !reader.optional(document, key)) return Vec2d{};
    return reader.point(reader.required(document, key, "", hint), key);
  };
  problem.start = query_point("start", overrides.start.has_value(), "[x, y], or --start X Y");
  problem.goal = query_point("goal", overrides.goal.has_value(), "[x, y], or --goal X Y");
  if (const Json* radius = reader.optional(document, "robot_radius"))
    problem.robot_radius = reader.coordinate(*radius, "robot_radius");
  if (const Json* bounds = reader.optional(document, "bounds")) {
    reader.object(*bounds, "bounds");
    reader.check_keys(*bounds, "bounds", {"min", "max"});
    problem.bounds = Bounds{reader.point(reader.required(*bounds, "min", "bounds"), "bounds.min"),
                            reader.point(reader.required(*bounds, "max", "bounds"), "bounds.max")};
  }
  if (const Json* obstacles = reader.optional(document, "obstacles")) {
    reader.array(*obstacles, "obstacles");
    problem.obstacles.reserve(obstacles->size());
    for (std::size_t i = 0; i < obstacles->size(); ++i)
      problem.obstacles.push_back(
          read_obstacle((*obstacles)[i], join_index("obstacles", i), reader));
  }
  if (const Json* planner = reader.optional(document, "planner"))
    read_planner(*planner, map.parameters, reader);
  return map;
}

}  // namespace

std::string message_without_field(const InvalidInput& e) {
  const std::string what = e.what();
  const std::string prefix = e.field() + ": ";
  if (!e.field().empty() && what.rfind(prefix, 0) == 0) return what.substr(prefix.size());
  return what;
}

namespace {

// The option that set a field, for messages about values the command line gave.
std::string overridden_field(const std::string& field, const MapOverrides& overrides) {
  const auto is = [&](const std::string& name) {
    return field == name || field.rfind(name + "[", 0) == 0;
  };
  if (overrides.start && is("start")) return "--start";
  if (overrides.goal && is("goal")) return "--goal";
  if (overrides.robot_radius && is("robot_radius")) return "--robot-radius";
  return field;
}

void validate_map(const MapFile& map, const std::string& source, const MapOverrides& overrides) {
  try {
    validate(map.problem, map.parameters);
  } catch (const InvalidInput& e) {
    throw MapError(source, overridden_field(e.field(), overrides), message_without_field(e));
  }
}

void check_override_coordinate(double value, const std::string& option) {
  if (!std::isfinite(value))
    throw MapError("", option, "expected a finite number, got " + short_number(value));
  if (std::fabs(value) > limits::max_coordinate)
    throw MapError("", option,
                   "magnitude above " + short_number(limits::max_coordinate) +
                       " (the limit), got " + short_number(value));
}

MapFile read_map_with(const Json& document, const std::string& source,
                      const MapOverrides& overrides) {
  const Reader reader(source);
  MapFile map = read_map_document(document, reader, overrides);
  if (overrides.start) {
    check_override_coordinate(overrides.start->x, "--start");
    check_override_coordinate(overrides.start->y, "--start");
    map.problem.start = *overrides.start;
  }
  if (overrides.goal) {
    check_override_coordinate(overrides.goal->x, "--goal");
    check_override_coordinate(overrides.goal->y, "--goal");
    map.problem.goal = *overrides.goal;
  }
  if (overrides.robot_radius) {
    check_override_coordinate(*overrides.robot_radius, "--robot-radius");
    map.problem.robot_radius = *overrides.robot_radius;
  }
  for (const std::string& assignment : overrides.planner) set_parameter(map.parameters, assignment);
  validate_map(map, source, overrides);
  return map;
}

// ---- writing --------------------------------------------------------------

// One line, with a space after ',' and ':' (nlohmann's compact form has none).
std::string dump_compact(const Json& value) {
  if (!value.is_structured()) return value.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out = value.is_object() ? "{" : "[";
  bool first = true;
  for (const auto& item : value.items()) {
    if (!first) out += ", ";
    first = false;
    if (value.is_object())
      out += Json(item.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": ";
    out += dump_compact(item.value());
  }
  return out + (value.is_object() ? "}" : "]");
}

// Whether dump_compact(value) has at most `budget` characters. Stops as soon as it has
// more, so that asking at every level of a large document (write_json) costs only the
// characters of one line per level, not the whole subtree each time.
bool compact_fits(const Json& value, std::size_t& budget) {
  const auto take = [&budget](std::size_t n) {
    if (n > budget) return false;
    budget -= n;
    return true;
  };
  if (!value.is_structured())
    return take(value.dump(-1, ' ', false, Json::error_handler_t::replace).size());
  if (!take(2)) return false;  // the brackets
  bool first = true;
  for (const auto& item : value.items()) {
    if (!first && !take(2)) return false;  // ", "
    first = false;
    if (value.is_object() &&
        !take(Json(item.key()).dump(-1, ' ', false, Json::error_handler_t::replace).size() + 2))
      return false;  // "key":
    if (!compact_fits(item.value(), budget)) return false;
  }
  return true;
}

// Writes `value` on one line when it fits in kLineWidth from `column`, and
// items of arrays (obstacles, path points) always on one line each; larger
// objects get one key per line.
void write_json(std::string& out, const Json& value, std::size_t indent, std::size_t column,
                bool array_item) {
  std::size_t budget = column < kLineWidth ? kLineWidth - column : 0;
  if (!value.is_structured() || value.empty() || array_item || compact_fits(value, budget)) {
    out += dump_compact(value);
    return;
  }
  const std::string inner(indent + 2, ' ');
  out += value.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (const auto& item : value.items()) {
    if (!first) out += ",\n";
    first = false;
    out += inner;
    std::size_t item_column = inner.size();
    if (value.is_object()) {
      const std::string key = Json(item.key()).dump() + ": ";
      out += key;
      item_column += key.size();
    }
    write_json(out, item.value(), indent + 2, item_column + 1, value.is_array());  // + 1: comma
  }
  out += "\n" + std::string(indent, ' ') + (value.is_object() ? "}" : "]");
}

std::string to_text(const Json& document) {
  std::string out;
  write_json(out, document, 0, 0, false);
  out += "\n";
  return out;
}

Json point_json(Vec2d p) {
  return Json::array({p.x, p.y});
}

void write_csv_number(std::ostream& out, double value) {
  out << format_number(value);
}

}  // namespace

MapError::MapError(std::string file, std::string field, const std::string& message, int line,
                   int column)
    : std::runtime_error(compose_what(file, field, message, line, column)),
      file_(std::move(file)),
      field_(std::move(field)),
      line_(line),
      column_(column) {}

MapFile parse_map(const std::string& text, const std::string& source,
                  const MapOverrides& overrides) {
  return read_map_with(parse_json_text(text, source, kMapLimits), source, overrides);
}

MapFile parse_map(const std::string& text, const std::string& source,
                  const std::vector<std::string>& overrides) {
  MapOverrides map_overrides;
  map_overrides.planner = overrides;
  return parse_map(text, source, map_overrides);
}

MapFile parse_map(const std::string& text, const std::string& source) {
  return parse_map(text, source, MapOverrides{});
}

MapFile read_map(const std::string& path, const MapOverrides& overrides) {
  const std::string source = path == "-" ? "<stdin>" : path;
  return read_map_with(read_json_file(path, kMapLimits), source, overrides);
}

MapFile read_map_file(const std::string& path, const std::vector<std::string>& overrides) {
  MapOverrides map_overrides;
  map_overrides.planner = overrides;
  return read_map(path, map_overrides);
}

MapFile read_map_file(const std::string& path) {
  return read_map(path);
}

namespace {

enum class Decimal { ok, not_decimal, out_of_range };

Decimal read_decimal(const std::string& text, double& value) {
  // [+-]? digits [. digits] [e [+-] digits], or [+-]? . digits [...]: what strtod reads
  // in decimal, without its hexadecimal, "inf", "nan" and leading spaces.
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t first = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - first;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa_digits = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa_digits += digits();
  }
  if (mantissa_digits == 0) return Decimal::not_decimal;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return Decimal::not_decimal;
  }
  if (i != text.size()) return Decimal::not_decimal;
  value = std::strtod(text.c_str(), nullptr);
  return std::isfinite(value) ? Decimal::ok : Decimal::out_of_range;  // +-HUGE_VAL on overflow
}

}  // namespace

std::optional<double> parse_decimal(const std::string& text) {
  double value = 0;
  if (read_decimal(text, value) != Decimal::ok) return std::nullopt;
  return value;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void set_parameter(PlannerParameters& parameters, const std::string& assignment) {
  const Reader reader("--set");
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos)
    reader.fail("", "expected key=value, got " + quoted_excerpt(assignment));
  const std::string key = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  const std::string field = join_key("planner", key);
  const PlannerKey* planner_key = find_planner_key(key);
  if (planner_key == nullptr)
    reader.fail(field, unknown_key_message(key, planner_key_names(), "planner key"));

  Json value;
  switch (planner_key->kind) {
    case PlannerKeyKind::choice:
      if (text.size() > limits::max_map_string_bytes)
        reader.fail(
            field, "longer than " + byte_count_text(limits::max_map_string_bytes) + " (the limit)");
      value = text;
      break;
    case PlannerKeyKind::boolean:
      if (text == "true" || text == "1") {
        value = true;
      } else if (text == "false" || text == "0") {
        value = false;
      } else {
        reader.fail(field, "expected true, false, 1 or 0, got " + quoted_excerpt(text));
      }
      break;
    case PlannerKeyKind::number:
    case PlannerKeyKind::integer: {
      // Decimal only: "0x10" (which strtod reads as 16), "inf" and "nan" are refused.
      double number_value = 0;
      const Decimal status = read_decimal(text, number_value);
      if (status == Decimal::out_of_range)
        reader.fail(field, "number out of range: " + quoted_excerpt(text));
      if (status != Decimal::ok)
        reader.fail(field,
                    std::string("expected ") +
                        (planner_key->kind == PlannerKeyKind::integer ? "an integer" : "a number") +
                        " in decimal, got " + quoted_excerpt(text));
      value = number_value;
      break;
    }
  }
  apply_planner_key(parameters, key, value, reader, field);
}

std::string map_to_json(const Problem& problem, const PlannerParameters* parameters,
                        bool with_query) {
  Json map = Json::object();
  if (!problem.name.empty()) map["name"] = problem.name;
  if (with_query) {
    map["start"] = point_json(problem.start);
    map["goal"] = point_json(problem.goal);
  }
  map["robot_radius"] = problem.robot_radius;
  if (problem.bounds)
    map["bounds"] = {{"min", point_json(problem.bounds->min)},
                     {"max", point_json(problem.bounds->max)}};
  Json obstacles = Json::array();
  for (const Obstacle& obstacle : problem.obstacles) {
    Json item = Json::object();
    item["type"] = to_string(obstacle.shape);
    item["center"] = point_json(obstacle.center);
    if (obstacle.shape == ObstacleShape::circle) {
      item["radius"] = obstacle.radius;
    } else {
      item["size"] = point_json(obstacle.size);
      item["angle_deg"] = obstacle.angle_deg;
    }
    if (obstacle.repulsion) item["repulsion"] = *obstacle.repulsion;
    obstacles.push_back(std::move(item));
  }
  map["obstacles"] = std::move(obstacles);
  if (parameters != nullptr) map["planner"] = planner_to_json(*parameters, EtaOutput::as_set);
  return to_text(map);
}

namespace {

Json result_document(const PlanResult& result) {
  Json document = Json::object();
  document["status"] = result.success() ? "success" : "failed";
  document["reason"] = to_string(result.reason);
  document["detail"] = result.detail;
  Json path = Json::array();
  for (const Vec2d& p : result.path) path.push_back(point_json(p));
  document["path"] = std::move(path);
  document["lambda"] = result.lambda;
  document["length"] = result.length;
  // Non-finite numbers (min_clearance is +infinity without obstacles) become null.
  document["min_clearance"] = result.min_clearance;
  document["stats"] = {
      {"steps", result.stats.steps},         {"newton_iterations", result.stats.newton_iterations},
      {"reversals", result.stats.reversals}, {"rotations", result.stats.rotations},
      {"time_ms", result.stats.time_ms},     {"legs", result.legs}};
  Json attempts = Json::array();
  for (const PlanAttempt& attempt : result.attempts)
    attempts.push_back({{"what", attempt.what},
                        {"reason", to_string(attempt.reason)},
                        {"steps", attempt.steps},
                        {"time_ms", attempt.time_ms}});
  document["attempts"] = std::move(attempts);
  if (!result.barrier.empty()) {
    // The certificate of no_path_exists (barrier.hpp): links in order round the cycle.
    Json barrier = Json::array();
    for (const BarrierLink& link : result.barrier) {
      Json item = Json::object();
      if (link.obstacle >= 0)
        item["obstacle"] = link.obstacle;
      else
        item["bounds"] = to_string(link.side);
      item["witness"] = {link.witness.x, link.witness.y};
      barrier.push_back(std::move(item));
    }
    document["barrier"] = std::move(barrier);
  }
  Json parameters = planner_to_json(result.parameters, EtaOutput::resolved);
  // Auto mode chooses the repulsions per leg, so the map's values were not used.
  if (result.parameters.mode == PlannerMode::paper) {
    Json repulsions = Json::array();
    for (const ModelObstacle& model : result.model) repulsions.push_back(model.repulsion);
    parameters["repulsions"] = std::move(repulsions);
  } else {
    parameters["repulsions"] = nullptr;
  }
  parameters["normalisation"] = {{"offset", point_json(result.normalisation.offset)},
                                 {"scale", result.normalisation.scale}};
  document["parameters"] = std::move(parameters);
  return document;
}

}  // namespace

std::string result_to_json(const PlanResult& result) {
  return to_text(result_document(result));
}

std::string result_to_json(const GridPlan& plan, const OccupancyGrid& grid,
                           const std::string& grid_file) {
  Json document = result_document(plan.result);
  Json summary = Json::object();
  summary["file"] = grid_file;
  summary["cells"] = {grid.width, grid.height};
  summary["resolution"] = grid.resolution;
  summary["origin"] = {grid.origin.x, grid.origin.y, grid.yaw};
  summary["blocked_cells"] = plan.blocked_cells;
  summary["rectangles"] = plan.rectangles;
  summary["removed_blobs"] = plan.removed_blobs;
  summary["removed_cells"] = plan.removed_cells;
  summary["model_ms"] = plan.model_ms;
  if (plan.result.success() || !plan.grid_check.message.empty()) {
    // The exact check of the path against the cells themselves (check_path_on_grid).
    summary["check"] = {{"ok", plan.grid_check.ok},
                        {"min_clearance", plan.grid_check.min_clearance},
                        {"message", plan.grid_check.message},
                        {"time_ms", plan.grid_check_ms}};
  }
  document["grid"] = std::move(summary);
  return to_text(document);
}

namespace {

std::vector<Vec2d> read_points(const Json& points, const std::string& field, const Reader& reader) {
  reader.array(points, field);
  std::vector<Vec2d> path;
  path.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    path.push_back(reader.point(points[i], join_index(field, i)));
  return path;
}

// The "path" of a result file's document.
std::vector<Vec2d> result_path(const Json& document, const Reader& reader) {
  reader.object(document, "");
  return read_points(reader.required(document, "path", "", "[[x, y], ...]"), "path", reader);
}

std::string trim(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

// CSV rows "x,y[,...]" from `source`, the first line possibly a header.
std::vector<Vec2d> read_csv_path(ByteSource& source, const std::string& name) {
  std::vector<Vec2d> path;
  std::string line;
  int line_number = 0;
  bool first_line = true;
  while (source.peek() != EOF) {
    ++line_number;
    line.clear();
    while (source.peek() != EOF && source.peek() != '\n') {
      if (line.size() >= limits::max_csv_line_bytes)
        throw MapError(
            name, "",
            "line longer than " + byte_count_text(limits::max_csv_line_bytes) + " (the limit)",
            line_number);
      line.push_back(static_cast<char>(source.peek()));
      source.advance();
    }
    source.advance();  // the line break
    std::vector<std::string> fields;
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = line.find(',', begin);
      fields.push_back(trim(line.substr(begin, comma - begin)));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    const bool header = first_line && !parse_decimal(fields[0]);
    first_line = false;
    if (header) continue;
    if (fields.size() < 2)
      throw MapError(name, "", "expected x,y (two numbers), got " + quoted_excerpt(line),
                     line_number);
    if (path.size() >= limits::max_path_points)
      throw MapError(name, "",
                     "more than " + std::to_string(limits::max_path_points) + " points (the limit)",
                     line_number);
    double coordinates[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const char* axis = k == 0 ? "x" : "y";
      double value = 0;
      const Decimal status = read_decimal(fields[k], value);
      if (status == Decimal::out_of_range)
        throw MapError(name, axis, "number out of range: " + quoted_excerpt(fields[k]),
                       line_number);
      if (status != Decimal::ok)
        throw MapError(name, axis, "expected a number, got " + quoted_excerpt(fields[k]),
                       line_number);
      if (std::fabs(value) > limits::max_coordinate)
        throw MapError(name, axis,
                       "magnitude above " + short_number(limits::max_coordinate) +
                           " (the limit), got " + short_number(value),
                       line_number);
      coordinates[k] = value;
    }
    path.push_back({coordinates[0], coordinates[1]});
  }
  if (source.over_file_limit())
    throw MapError(
        name, "",
        "larger than " + byte_count_text(limits::max_file_bytes) + " (the limit for input files)");
  return path;
}

// A count from another program's file: the number when it is a whole number within
// [0, LONG_MAX], otherwise `fallback` (a cast of 1e300 to long would be undefined).
long count_or(const Json* value, long fallback) {
  if (value == nullptr || !value->is_number()) return fallback;
  if (value->is_number_unsigned())
    return value->get<unsigned long long>() <=
                   static_cast<unsigned long long>(std::numeric_limits<long>::max())
               ? static_cast<long>(value->get<unsigned long long>())
               : fallback;
  if (value->is_number_integer()) {
    const long long integer_value = value->get<long long>();
    return integer_value >= 0 && integer_value <= std::numeric_limits<long>::max()
               ? static_cast<long>(integer_value)
               : fallback;
  }
  const double number_value = value->get<double>();
  // 2^63 is exactly representable; every double below it converts.
  constexpr double kLongLimit = 9223372036854775808.0;
  if (!(number_value >= 0 && number_value < kLongLimit) || std::floor(number_value) != number_value)
    return fallback;
  return static_cast<long>(number_value);
}

// A planner key's value as `--set` takes it (auto, 1, 1e-06, true): numbers in at most
// 6 significant digits when that reads back as the same number, otherwise in 17.
std::string planner_value_text(const PlannerKey& key, const PlannerParameters& parameters) {
  switch (key.kind) {
    case PlannerKeyKind::number: {
      const double value = parameters.*key.number;
      const std::string text = short_number(value);
      return std::strtod(text.c_str(), nullptr) == value ? text : format_number(value);
    }
    case PlannerKeyKind::integer: return std::to_string(key.integer_value(parameters));
    case PlannerKeyKind::boolean: return parameters.*key.boolean ? "true" : "false";
    case PlannerKeyKind::choice: return key.choice_name(parameters);
  }
  return "";
}

// " text |" for a Markdown table row, with '|' (which would end the cell) escaped.
std::string markdown_cell(const std::string& text) {
  std::string cell = text.empty() ? "" : " ";
  for (const char ch : text) {
    if (ch == '|') cell += '\\';
    cell += ch;
  }
  return cell + " |";
}

}  // namespace

const std::vector<PlannerKeyHelp>& planner_key_help() {
  static const std::vector<PlannerKeyHelp> help = [] {
    const PlannerParameters defaults{};
    std::vector<PlannerKeyHelp> result;
    for (const PlannerKey& key : kPlannerKeys)
      result.push_back({key.name, planner_value_text(key, defaults), key.doc, key.unit, key.range});
    return result;
  }();
  return help;
}

std::string planner_keys_markdown() {
  std::string text = "| key | default | unit | values | meaning |\n|---|---|---|---|---|\n";
  for (const PlannerKeyHelp& key : planner_key_help()) {
    // The default as a map file writes it: strings in quotes.
    const PlannerKey* table_key = find_planner_key(key.name);
    const std::string default_value = table_key->kind == PlannerKeyKind::choice
                                          ? "`\"" + key.default_value + "\"`"
                                          : key.default_value;
    text += "|" + markdown_cell("`" + key.name + "`") + markdown_cell(default_value) +
            markdown_cell(key.unit) + markdown_cell(key.range) + markdown_cell(key.meaning) + "\n";
  }
  return text;
}

std::vector<Vec2d> read_path_file(const std::string& path) {
  const InputFile file(path);
  const std::string name = file.name();
  ByteSource source(file.buffer(), max_token_bytes(kResultLimits));
  // The first byte that is not white space tells the format.
  while (source.peek() != EOF && std::strchr(" \t\r\n", source.peek()) != nullptr) source.advance();
  if (source.peek() == EOF) {
    file.check_read();
    throw MapError(name, "",
                   source.over_file_limit()
                       ? "larger than " + byte_count_text(limits::max_file_bytes) +
                             " (the limit for input files)"
                       : "empty file (expected a result file, a JSON array [[x, y], ...] or "
                         "CSV rows x,y)");
  }
  const Reader reader(name);
  std::vector<Vec2d> points;
  if (source.peek() == '{') {
    points = result_path(parse_json(source, name, kResultLimits), reader);
  } else if (source.peek() == '[') {
    points = read_points(parse_json(source, name, kResultLimits), "", reader);
  } else {
    points = read_csv_path(source, name);
  }
  file.check_read();
  return points;
}

std::vector<Vec2d> read_result_path(const std::string& path) {
  return read_path_file(path);
}

PlanResult read_result_file(const std::string& path, const PlannerParameters& parameters) {
  const Json document = read_json_file(path, kResultLimits);
  const Reader reader(path == "-" ? "<stdin>" : path);
  PlanResult result;
  result.parameters = parameters;
  result.path = result_path(document, reader);
  result.length = path_length(result.path);

  // The rest is optional and may come from another planner: use what is well-formed.
  const Json* status = reader.optional(document, "status");
  const bool success = status && status->is_string() && status->get<std::string>() == "success";
  result.reason = success ? PlanReason::goal_reached : PlanReason::corrector_failed;
  if (const Json* reason = reader.optional(document, "reason"); reason && reason->is_string()) {
    // PlanReason has no "count": walk the enumerators until to_string stops knowing them.
    constexpr int kMaxReasons = 256;
    for (int i = 0; i < kMaxReasons; ++i) {
      const auto candidate = static_cast<PlanReason>(i);
      const std::string name = to_string(candidate);
      if (name == "unknown") break;
      if (reason->get<std::string>() == name) result.reason = candidate;
    }
  }
  if (const Json* detail = reader.optional(document, "detail"); detail && detail->is_string())
    result.detail = detail->get<std::string>();
  if (const Json* lambda = reader.optional(document, "lambda"); lambda && lambda->is_array()) {
    for (const Json& value : *lambda)
      result.lambda.push_back(value.is_number() ? value.get<double>()
                                                : std::numeric_limits<double>::quiet_NaN());
  }
  const auto number_or = [&](const Json& object_value, const char* key, double fallback) {
    const Json* value = reader.optional(object_value, key);
    return value && value->is_number() ? value->get<double>() : fallback;
  };
  result.min_clearance = number_or(document, "min_clearance", result.min_clearance);
  if (const Json* stats = reader.optional(document, "stats"); stats && stats->is_object()) {
    result.stats.steps = count_or(reader.optional(*stats, "steps"), 0);
    result.stats.newton_iterations = count_or(reader.optional(*stats, "newton_iterations"), 0);
    result.stats.reversals = count_or(reader.optional(*stats, "reversals"), 0);
    result.stats.rotations = count_or(reader.optional(*stats, "rotations"), 0);
    result.stats.time_ms = number_or(*stats, "time_ms", 0);
    result.legs = count_or(reader.optional(*stats, "legs"), 1);
  }
  if (const Json* barrier = reader.optional(document, "barrier"); barrier && barrier->is_array()) {
    // A link that is not ours in form is dropped: the barrier is shown, not trusted.
    for (const Json& item : *barrier) {
      if (!item.is_object()) continue;
      BarrierLink link;
      const Json* obstacle = reader.optional(item, "obstacle");
      const Json* side = reader.optional(item, "bounds");
      const Json* witness = reader.optional(item, "witness");
      if (!witness || !witness->is_array() || witness->size() != 2 || !(*witness)[0].is_number() ||
          !(*witness)[1].is_number())
        continue;
      link.witness = {(*witness)[0].get<double>(), (*witness)[1].get<double>()};
      if (obstacle && obstacle->is_number_integer() && obstacle->get<long>() >= 0) {
        link.obstacle = obstacle->get<long>();
      } else if (side && side->is_string()) {
        for (BoundsSide b :
             {BoundsSide::left, BoundsSide::bottom, BoundsSide::right, BoundsSide::top})
          if (side->get<std::string>() == to_string(b)) link.side = b;
        if (link.side == BoundsSide::none) continue;
      } else {
        continue;
      }
      result.barrier.push_back(link);
    }
  }
  if (const Json* used = reader.optional(document, "parameters"); used && used->is_object()) {
    // Another planner's keys may share our names with other meanings or types:
    // a value we cannot use is ignored, and the key keeps its value from `parameters`.
    for (const auto& item : used->items()) {
      if (find_planner_key(item.key()) == nullptr) continue;
      PlannerParameters candidate = result.parameters;
      try {
        apply_planner_key(candidate, item.key(), item.value(), reader,
                          join_key("parameters", item.key()));
      } catch (const MapError&) {
        continue;
      }
      result.parameters = candidate;
    }
  }
  return result;
}

void write_path_csv(std::ostream& out, const PlanResult& result) {
  out << "x,y,lambda\n";
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    write_csv_number(out, result.path[i].x);
    out << ',';
    write_csv_number(out, result.path[i].y);
    out << ',';
    if (i < result.lambda.size()) write_csv_number(out, result.lambda[i]);
    out << '\n';
  }
}

void write_trace_header(std::ostream& out) {
  out << "step,cx,cy,clambda,r,px,py,plambda,x,y,lambda,newton_iterations,reversal,rotations,mu\n";
}

void write_trace_row(std::ostream& out, const StepRecord<double>& record) {
  out << record.step;
  for (const double value : {record.centre.x, record.centre.y, record.centre.lambda, record.radius,
                             record.predictor.x, record.predictor.y, record.predictor.lambda,
                             record.point.x, record.point.y, record.point.lambda}) {
    out << ',';
    write_csv_number(out, value);
  }
  out << ',' << record.newton_iterations << ',' << (record.reversal ? 1 : 0) << ','
      << record.rotations << ',';
  write_csv_number(out, record.mu);
  out << '\n';
}

}  // namespace homotopath::io
