#include "verify/trace_source.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "verify/excerpt.h"

namespace ltlc::verify::detail {

LineSource::LineSource(int fd, bool owned, const ReaderOptions& opt)
    : fd_(fd), owned_(owned), max_line_(opt.max_line_bytes) {
  buf_.resize(opt.max_line_bytes + std::max<std::size_t>(opt.block_bytes, 4096) + 1 + kPad);
}

LineSource::LineSource(std::string text, const ReaderOptions& opt)
    : fd_(-1), owned_(false), max_line_(opt.max_line_bytes), eof_(true) {
  buf_.assign(text.begin(), text.end());
  end_ = buf_.size();
  buf_.resize(end_ + kPad, '\0');
}

LineSource::~LineSource() {
  if (owned_ && fd_ >= 0) ::close(fd_);
}

bool LineSource::fill(Diagnostics& diags, const std::string& name) {
  if (pos_ > 0) {
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    end_ -= pos_;
    pos_ = 0;
  }
  const std::size_t room = buf_.size() - kPad - end_;
  if (room == 0) return true;  // full: the caller sees a line longer than the limit
  ssize_t n;
  do {
    n = ::read(fd_, buf_.data() + end_, room);
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    diags.error("io-error", {}, "cannot read '" + name + "': " + std::strerror(errno));
    return false;
  }
  if (n == 0) eof_ = true;
  end_ += static_cast<std::size_t>(n);
  return true;
}

bool LineSource::next(std::string_view& line, Diagnostics& diags, const std::string& name) {
  for (;;) {
    const char* base = buf_.data();
    const void* nl = pos_ < end_ ? std::memchr(base + pos_, '\n', end_ - pos_) : nullptr;
    std::size_t stop = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - base) : end_;
    if (stop - pos_ > max_line_) {
      ++line_;
      std::string_view head(base + pos_, std::min<std::size_t>(stop - pos_, 120));
      diags.add(excerpt_error("line-too-long", name, line_, head, 0, head.size(),
                              "line longer than " + std::to_string(max_line_) +
                                  " bytes (the limit of the trace reader)"));
      return false;
    }
    if (nl || (eof_ && pos_ < end_)) {
      line = std::string_view(base + pos_, stop - pos_);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      pos_ = nl ? stop + 1 : end_;
      ++line_;
      return true;
    }
    if (eof_) return false;
    if (!fill(diags, name)) return false;
  }
}

bool LineSource::window(const char*& begin, const char*& end, Diagnostics& diags,
                        const std::string& name) {
  for (;;) {
    if (pos_ < end_) {
      const char* base = buf_.data();
      const void* last = ::memrchr(base + pos_, '\n', end_ - pos_);
      if (last) {
        begin = base + pos_;
        end = static_cast<const char*>(last) + 1;
        return true;
      }
      if (eof_) {
        buf_[end_++] = '\n';  // the spare byte
        continue;
      }
      if (end_ - pos_ > max_line_) return false;
    } else if (eof_) {
      return false;
    }
    const std::size_t before = end_ - pos_;
    if (!fill(diags, name)) return false;
    if (end_ - pos_ == before && !eof_) return false;  // no room: an over-long line
  }
}

std::vector<Slot> slots_of(std::span<const Field> fields, std::size_t counts[3]) {
  std::vector<Slot> slots;
  counts[0] = counts[1] = counts[2] = 0;
  for (const Field& f : fields) {
    std::size_t k = static_cast<std::size_t>(f.kind);
    slots.push_back({f.kind, counts[k]++});
  }
  return slots;
}

void size_sample(Sample& s, const std::size_t counts[3]) {
  s.bools.resize(counts[0]);
  s.numbers.resize(counts[1]);
  s.texts.resize(counts[2]);
}

std::string list_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out.empty() ? "(none)" : out;
}

std::string pick_time_column(const std::vector<std::string>& cols) {
  for (const char* c : {"t", "time", "step"}) {
    if (std::find(cols.begin(), cols.end(), c) != cols.end()) return c;
  }
  return {};
}

const char* kind_name(FieldKind k) {
  switch (k) {
    case FieldKind::Boolean:
      return "a 0/1 predicate value";
    case FieldKind::Number:
      return "a number";
    case FieldKind::Text:
      return "a value";
  }
  return "a value";
}

}  // namespace ltlc::verify::detail
