#include "fuzzygait/motion/bvh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>

#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::size_t kMaxReported = 50;

struct Token {
  std::size_t line = 0, column = 0;
  std::string_view text;
};

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::optional<BvhChannel> channel_named(std::string_view name) {
  static constexpr std::pair<const char*, BvhChannel> kNames[] = {
      {"Xposition", BvhChannel::kXposition}, {"Yposition", BvhChannel::kYposition},
      {"Zposition", BvhChannel::kZposition}, {"Xrotation", BvhChannel::kXrotation},
      {"Yrotation", BvhChannel::kYrotation}, {"Zrotation", BvhChannel::kZrotation}};
  for (const auto& [text, channel] : kNames) {
    if (equals_ignoring_case(name, text)) return channel;
  }
  return std::nullopt;
}

// The hierarchy as tokens; braces are tokens of their own even when glued to a word.
class HierarchyParser {
 public:
  HierarchyParser(const std::vector<detail::TextLine>& lines, const std::string& file,
                  const BvhLimits& limits, Diagnostics& errors)
      : lines_(lines), file_(file), limits_(limits), errors_(errors) {}

  // Parses from the first line to MOTION; returns the index of the line after MOTION, or nullopt.
  std::optional<std::size_t> parse(BvhClip& clip) {
    bool ok = ensure_token() ? equals_ignoring_case(peek().text, "HIERARCHY") || fail("expected HIERARCHY")
                             : fail("expected HIERARCHY, found an empty file");
    if (ok) advance();
    ok = ok && ((ensure_token() && equals_ignoring_case(peek().text, "ROOT")) ||
                fail("expected ROOT and the root joint's name"));
    ok = ok && parse_joint(clip, -1, 1);
    ok = ok && ((ensure_token() && equals_ignoring_case(peek().text, "MOTION")) ||
                fail("expected MOTION after the root joint's closing '}' (one ROOT per file)"));
    if (!ok) return std::nullopt;
    if (index_ + 1 < tokens_.size()) {
      index_ += 1;
      fail("expected nothing after MOTION on its line");
      return std::nullopt;
    }
    return line_ + 1;
  }

 private:
  bool fail(const std::string& message) {
    const Token t = at_end() ? Token{lines_.empty() ? 1 : lines_.back().number, 0, {}} : peek();
    std::string text = message;
    if (!t.text.empty()) text.append(", found '").append(t.text.substr(0, 40)).append("'");
    if (errors_.size() < kMaxReported) errors_.push_back({file_, t.line, t.column, text});
    return false;
  }

  bool at_end() const { return line_ >= lines_.size() || index_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[index_]; }
  void advance() { ++index_; }

  // Loads the tokens of the next non-empty line; false at the end of the text.
  bool next_line_tokens() {
    line_ = loaded_ ? line_ + 1 : line_;
    loaded_ = true;
    for (; line_ < lines_.size(); ++line_) {
      if (lines_[line_].text.size() > limits_.max_line_length) {
        index_ = tokens_.size();
        errors_.push_back(
            {file_, lines_[line_].number, 0,
             "line too long (at most " + std::to_string(limits_.max_line_length) + " characters expected)"});
        return false;
      }
      tokenize(lines_[line_]);
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  bool ensure_token() {
    while (index_ >= tokens_.size()) {
      if (!next_line_tokens()) return false;
    }
    return true;
  }

  void tokenize(const detail::TextLine& line) {
    tokens_.clear();
    index_ = 0;
    detail::split_words(line.text, words_);
    for (const auto& w : words_) {
      std::size_t start = 0;
      for (std::size_t i = 0; i <= w.text.size(); ++i) {
        const bool brace = i < w.text.size() && (w.text[i] == '{' || w.text[i] == '}');
        if (i == w.text.size() || brace) {
          if (i > start) tokens_.push_back({line.number, w.column + start, w.text.substr(start, i - start)});
          if (brace) tokens_.push_back({line.number, w.column + i, w.text.substr(i, 1)});
          start = i + 1;
        }
      }
    }
  }

  // The joint name: the rest of the keyword's line up to a '{', spaces kept ("Bip01 L Thigh").
  std::optional<std::string> take_name() {
    std::string name;
    while (index_ < tokens_.size() && peek().text != "{") {
      if (!name.empty()) name += ' ';
      name += peek().text;
      advance();
    }
    if (name.empty()) {
      fail("expected a joint name on the same line");
      return std::nullopt;
    }
    return name;
  }

  bool expect(std::string_view what) {
    if (!ensure_token() || peek().text != what) {
      fail("expected '" + std::string(what) + "'");
      return false;
    }
    advance();
    return true;
  }

  bool take_number(double& value, const char* what) {
    if (!ensure_token() || !detail::parse_number(peek().text, value)) {
      fail(std::string("expected a number (") + what + ")");
      return false;
    }
    advance();
    return true;
  }

  bool take_offset(Vec3& offset) {
    advance();  // OFFSET
    return take_number(offset.x, "OFFSET x") && take_number(offset.y, "OFFSET y") &&
           take_number(offset.z, "OFFSET z");
  }

  bool take_channels(BvhClip& clip, BvhJoint& joint) {
    advance();  // CHANNELS
    double count = 0.0;
    if (!take_number(count, "the channel count")) return false;
    if (count < 0.0 || count > 6.0 || count != static_cast<double>(static_cast<int>(count))) {
      --index_;
      fail("expected a channel count from 0 to 6");
      return false;
    }
    joint.first_channel = clip.channel_count;
    for (int c = 0; c < static_cast<int>(count); ++c) {
      const auto channel = ensure_token() ? channel_named(peek().text) : std::nullopt;
      if (!channel) {
        fail("expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
        return false;
      }
      if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end()) {
        fail("expected each channel once per joint");
        return false;
      }
      joint.channels.push_back(*channel);
      advance();
    }
    clip.channel_count += joint.channels.size();
    return true;
  }

  bool parse_end_site(BvhJoint& joint) {
    advance();  // End
    if (!ensure_token() || !equals_ignoring_case(peek().text, "Site")) {
      fail("expected 'Site' after 'End'");
      return false;
    }
    advance();
    if (!expect("{")) return false;
    if (!ensure_token() || !equals_ignoring_case(peek().text, "OFFSET")) {
      fail("expected OFFSET in End Site");
      return false;
    }
    if (!take_offset(joint.end_site)) return false;
    joint.has_end_site = true;
    return expect("}");
  }

  // At ROOT or JOINT: the keyword, the name, and the block.
  bool parse_joint(BvhClip& clip, int parent, std::size_t depth) {
    if (depth > limits_.max_depth) {
      return fail("hierarchy too deep (at most " + std::to_string(limits_.max_depth) + " levels expected)");
    }
    if (clip.joints.size() >= limits_.max_joints) {
      return fail("too many joints (at most " + std::to_string(limits_.max_joints) + " expected)");
    }
    advance();  // ROOT / JOINT
    const auto name = take_name();
    if (!name) return false;
    const auto index = static_cast<int>(clip.joints.size());
    clip.joints.push_back({*name, parent, {}, {}, 0, false, {}});
    if (!expect("{")) return false;
    while (true) {
      if (!ensure_token()) return fail("expected '}' closing joint '" + *name + "'");
      const std::string_view word = peek().text;
      auto& joint = clip.joints[static_cast<std::size_t>(index)];
      if (equals_ignoring_case(word, "OFFSET")) {
        if (!take_offset(joint.offset)) return false;
      } else if (equals_ignoring_case(word, "CHANNELS")) {
        if (!take_channels(clip, joint)) return false;
      } else if (equals_ignoring_case(word, "JOINT")) {
        if (!parse_joint(clip, index, depth + 1)) return false;
      } else if (equals_ignoring_case(word, "End")) {
        if (!parse_end_site(joint)) return false;
      } else if (word == "}") {
        advance();
        return true;
      } else {
        return fail("expected OFFSET, CHANNELS, JOINT, End Site or '}'");
      }
    }
  }

  const std::vector<detail::TextLine>& lines_;
  const std::string& file_;
  const BvhLimits& limits_;
  Diagnostics& errors_;
  std::size_t line_ = 0;
  bool loaded_ = false;
  std::vector<Token> tokens_;
  std::size_t index_ = 0;
  std::vector<detail::TextField> words_;
};

// "Frames: N" and "Frame Time: t", then one row of channel_count numbers per frame.
class MotionParser {
 public:
  MotionParser(const std::vector<detail::TextLine>& lines, std::size_t first, std::size_t remaining_bytes,
               const std::string& file, const BvhLimits& limits, Diagnostics& errors)
      : lines_(lines),
        line_(first),
        remaining_bytes_(remaining_bytes),
        file_(file),
        limits_(limits),
        errors_(errors) {}

  bool parse(BvhClip& clip) {
    if (!parse_frame_count(clip) || !parse_frame_time(clip)) return false;
    clip.values.resize(clip.frame_count * clip.channel_count);
    std::size_t rows = 0;
    for (; line_ < lines_.size(); ++line_) {
      const auto& line = lines_[line_];
      detail::split_words(line.text, words_);
      if (words_.empty()) continue;
      if (rows == clip.frame_count) {
        report(line.number, words_.front().column,
               "expected no more rows than 'Frames: " + std::to_string(clip.frame_count) + "'");
        break;
      }
      read_row(line, clip, rows++);
    }
    if (rows < clip.frame_count) {
      report(lines_.empty() ? 0 : lines_.back().number, 0,
             "expected " + std::to_string(clip.frame_count) + " frame rows as 'Frames:' says, found " +
                 std::to_string(rows));
    }
    return errors_.empty();
  }

 private:
  void report(std::size_t line, std::size_t column, std::string message) {
    if (errors_.size() < kMaxReported) errors_.push_back({file_, line, column, std::move(message)});
  }

  // The words of the next non-empty line, or false.
  bool next_words() {
    for (; line_ < lines_.size(); ++line_) {
      detail::split_words(lines_[line_].text, words_);
      if (!words_.empty()) return true;
    }
    return false;
  }

  std::size_t current_line() const { return line_ < lines_.size() ? lines_[line_].number : 0; }

  bool parse_frame_count(BvhClip& clip) {
    double count = 0.0;
    const bool shape = next_words() && words_.size() == 2 && equals_ignoring_case(words_[0].text, "Frames:");
    if (!shape || !detail::parse_number(words_[1].text, count)) {
      report(current_line(), 1, "expected 'Frames: N' after MOTION");
      return false;
    }
    if (count < 1.0 || count > static_cast<double>(limits_.max_frames) ||
        count != static_cast<double>(static_cast<std::size_t>(count))) {
      report(current_line(), words_[1].column,
             "expected a frame count from 1 to " + std::to_string(limits_.max_frames) + ", found " +
                 std::string(words_[1].text.substr(0, 40)));
      return false;
    }
    clip.frame_count = static_cast<std::size_t>(count);
    // Every value takes at least two bytes (a digit and a separator): a count the file cannot hold is
    // refused before the values are allocated.
    const std::size_t needed = clip.frame_count * std::max<std::size_t>(clip.channel_count, 1);
    if (needed > remaining_bytes_ / 2) {
      report(current_line(), words_[1].column,
             "'Frames: " + std::to_string(clip.frame_count) + "' with " + std::to_string(clip.channel_count) +
                 " channels cannot fit in the rest of the file");
      return false;
    }
    ++line_;
    return true;
  }

  bool parse_frame_time(BvhClip& clip) {
    const bool shape = next_words() && words_.size() == 3 && equals_ignoring_case(words_[0].text, "Frame") &&
                       equals_ignoring_case(words_[1].text, "Time:");
    if (!shape || !detail::parse_number(words_[2].text, clip.frame_time_s)) {
      report(current_line(), 1, "expected 'Frame Time: seconds' after 'Frames:'");
      return false;
    }
    if (!(clip.frame_time_s > 1e-6 && clip.frame_time_s <= 10.0)) {
      report(current_line(), words_[2].column, "expected a frame time from 1e-6 to 10 s");
      return false;
    }
    ++line_;
    return true;
  }

  void read_row(const detail::TextLine& line, BvhClip& clip, std::size_t row) {
    if (line.text.size() > limits_.max_line_length) {
      report(line.number, 0,
             "line too long (at most " + std::to_string(limits_.max_line_length) + " characters expected)");
      return;
    }
    if (words_.size() != clip.channel_count) {
      report(line.number, 0,
             "expected " + std::to_string(clip.channel_count) + " channel values, found " +
                 std::to_string(words_.size()));
      return;
    }
    double* out = clip.values.data() + row * clip.channel_count;
    for (std::size_t c = 0; c < words_.size(); ++c) {
      if (!detail::parse_number(words_[c].text, out[c])) {
        report(line.number, words_[c].column,
               "expected a number, found '" + std::string(words_[c].text.substr(0, 40)) + "'");
        return;
      }
    }
  }

  const std::vector<detail::TextLine>& lines_;
  std::size_t line_;
  std::size_t remaining_bytes_;
  const std::string& file_;
  const BvhLimits& limits_;
  Diagnostics& errors_;
  std::vector<detail::TextField> words_;
};

Mat3 channel_rotation(BvhChannel channel, double degrees) {
  const double rad = degrees_to_radians(degrees);
  switch (channel) {
    case BvhChannel::kXrotation:
      return axis_rotation(0, rad);
    case BvhChannel::kYrotation:
      return axis_rotation(1, rad);
    case BvhChannel::kZrotation:
      return axis_rotation(2, rad);
    default:
      return {};
  }
}

}  // namespace

int BvhClip::find(std::string_view name) const {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

Result<BvhClip> parse_bvh(std::string_view text, const std::string& file_name, const BvhLimits& limits) {
  Diagnostics errors;
  const auto lines = detail::split_lines(text);
  BvhClip clip;
  HierarchyParser hierarchy(lines, file_name, limits, errors);
  const auto motion_line = hierarchy.parse(clip);
  if (!motion_line) return errors;
  const std::size_t consumed = *motion_line < lines.size()
                                   ? static_cast<std::size_t>(lines[*motion_line].text.data() - text.data())
                                   : text.size();
  MotionParser motion(lines, *motion_line, text.size() - consumed, file_name, limits, errors);
  if (!motion.parse(clip)) return errors;
  return clip;
}

Result<BvhClip> read_bvh(const std::filesystem::path& path, const BvhLimits& limits) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_bvh(*text, path.string(), limits);
}

void bvh_pose(const BvhClip& clip, std::size_t frame, BvhPose& out) {
  const std::size_t n = clip.joints.size();
  out.joint.resize(n);
  out.end_site.resize(n);
  out.rotation.resize(n);
  const double* values = frame < clip.frame_count ? clip.frame(frame) : nullptr;
  for (std::size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = clip.joints[j];
    Vec3 translation = joint.offset;
    Mat3 local;
    for (std::size_t c = 0; values != nullptr && c < joint.channels.size(); ++c) {
      const double v = values[joint.first_channel + c];
      switch (joint.channels[c]) {
        case BvhChannel::kXposition:
          translation.x = v;
          break;
        case BvhChannel::kYposition:
          translation.y = v;
          break;
        case BvhChannel::kZposition:
          translation.z = v;
          break;
        default:
          local = local * channel_rotation(joint.channels[c], v);
          break;
      }
    }
    if (joint.parent < 0) {
      out.joint[j] = translation;
      out.rotation[j] = local;
    } else {
      const auto p = static_cast<std::size_t>(joint.parent);
      out.joint[j] = out.joint[p] + out.rotation[p] * translation;
      out.rotation[j] = out.rotation[p] * local;
    }
    out.end_site[j] = out.joint[j] + out.rotation[j] * joint.end_site;
  }
}

void bvh_rest_pose(const BvhClip& clip, BvhPose& out) {
  bvh_pose(clip, clip.frame_count, out);
}

}  // namespace fuzzygait::motion
