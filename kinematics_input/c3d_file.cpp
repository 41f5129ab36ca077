#include "kinematics_input/c3d_file.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"

namespace jointload::kin {
namespace {

constexpr std::size_t kBlock = 512;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(std::string(" \t\r\n\0", 5));
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(std::string(" \t\r\n\0", 5));
  return s.substr(first, last - first + 1);
}

// Bounds-checked access to the file's bytes in its processor format.
class Decoder {
 public:
  Decoder(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  void set_processor(C3dProcessor p) { processor_ = p; }
  std::size_t size() const { return bytes_.size(); }

  void need(std::size_t offset, std::size_t count, const std::string& what) const {
    if (offset > bytes_.size() || count > bytes_.size() - offset)
      throw InputError(location(source_, 0, what) + "file truncated: needs bytes " +
                       std::to_string(offset) + ".." + std::to_string(offset + count) +
                       ", the file has " + std::to_string(bytes_.size()));
  }
  std::uint8_t u8(std::size_t offset) const { return static_cast<std::uint8_t>(bytes_[offset]); }
  std::int8_t i8(std::size_t offset) const { return static_cast<std::int8_t>(u8(offset)); }
  std::uint16_t u16(std::size_t offset) const {
    const unsigned b0 = u8(offset), b1 = u8(offset + 1);
    return static_cast<std::uint16_t>(processor_ == C3dProcessor::Mips ? (b0 << 8) | b1
                                                                       : (b1 << 8) | b0);
  }
  std::int16_t i16(std::size_t offset) const { return static_cast<std::int16_t>(u16(offset)); }
  double f32(std::size_t offset) const {
    const std::uint32_t b0 = u8(offset), b1 = u8(offset + 1), b2 = u8(offset + 2),
                        b3 = u8(offset + 3);
    if (processor_ == C3dProcessor::Dec) {
      // VAX F-floating: word 0 = sign, 8-bit exponent (bias 128), high 7 fraction bits; word 1 =
      // low 16 fraction bits; each word little-endian. Value 0.1f x 2^(e - 128), hidden bit.
      const std::uint32_t w0 = b0 | (b1 << 8), w1 = b2 | (b3 << 8);
      const int exponent = static_cast<int>((w0 >> 7) & 0xFF);
      const bool negative = (w0 & 0x8000) != 0;
      if (exponent == 0) return negative ? kNaN : 0.0;  // reserved operand : true zero
      const std::uint32_t fraction = ((w0 & 0x7F) << 16) | w1;
      const double value = std::ldexp(1.0 + fraction / 8388608.0, exponent - 129);
      return negative ? -value : value;
    }
    const std::uint32_t bits = processor_ == C3dProcessor::Mips
                                   ? (b0 << 24) | (b1 << 16) | (b2 << 8) | b3
                                   : (b3 << 24) | (b2 << 16) | (b1 << 8) | b0;
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::string text(std::size_t offset, std::size_t count) const {
    return bytes_.substr(offset, count);
  }

 private:
  const std::string& bytes_;
  const std::string& source_;
  C3dProcessor processor_ = C3dProcessor::Intel;
};

struct Header {
  int parameter_block = 0;
  int points = 0;
  int analog_per_frame = 0;
  int first_frame = 0;
  int last_frame = 0;
  double scale = 0.0;
  int data_start = 0;
  int analog_samples_per_frame = 0;
  double rate = 0.0;
};

Header read_header(const Decoder& d) {
  Header h;
  h.points = d.u16(2);
  h.analog_per_frame = d.u16(4);
  h.first_frame = d.u16(6);
  h.last_frame = d.u16(8);
  h.scale = d.f32(12);
  h.data_start = d.u16(16);
  h.analog_samples_per_frame = d.u16(18);
  h.rate = d.f32(20);
  return h;
}

C3dParameters read_parameters(const Decoder& d, std::size_t base, const std::string& source) {
  const int blocks = d.u8(base + 2);
  if (blocks < 1)
    throw InputError(location(source, 0, "parameter section") +
                     "block count (parameter byte 3) is 0");
  const std::size_t end = base + blocks * kBlock;
  d.need(base, std::min(end, base + kBlock), "parameter section");
  const std::size_t limit = std::min(end, d.size());
  C3dParameters parameters;
  std::map<int, std::string> group_names;
  std::vector<std::pair<int, C3dParameter>> pending;
  std::size_t pos = base + 4;
  while (pos + 2 <= limit) {
    const int raw_length = d.i8(pos);
    const int id = d.i8(pos + 1);
    if (raw_length == 0) break;  // some writers end the section with an empty record
    const std::size_t length = static_cast<std::size_t>(std::abs(raw_length));
    const std::string where = "parameter record at byte " + std::to_string(pos);
    if (pos + 2 + length + 2 > limit)
      throw InputError(location(source, 0, where) + "runs past the parameter section (" +
                       std::to_string(blocks) + " blocks)");
    const std::string name = upper(d.text(pos + 2, length));
    const std::size_t offset_pos = pos + 2 + length;
    const int next = d.i16(offset_pos);
    std::size_t p = offset_pos + 2;
    auto need = [&](std::size_t count, const std::string& what) {
      if (p + count > limit)
        throw InputError(location(source, 0, (id < 0 ? "group " : "parameter ") + name) + what +
                         " runs past the parameter section");
    };
    if (id == 0) throw InputError(location(source, 0, where) + "'" + name + "' has group id 0");
    if (id < 0) {
      need(1, "description");
      const std::size_t dlen = d.u8(p);
      need(1 + dlen, "description");
      group_names[-id] = name;
      parameters.add_group(name, trim(d.text(p + 1, dlen)));
    } else {
      C3dParameter parameter;
      parameter.name = name;
      parameter.locked = raw_length < 0;
      need(2, "type");
      parameter.type = d.i8(p);
      const int ndims = d.u8(p + 1);
      p += 2;
      if (parameter.type != -1 && parameter.type != 1 && parameter.type != 2 && parameter.type != 4)
        throw InputError(location(source, 0, "parameter " + name) + "data type " +
                         std::to_string(parameter.type) + " is not -1, 1, 2 or 4");
      if (ndims > 7)
        throw InputError(location(source, 0, "parameter " + name) + std::to_string(ndims) +
                         " dimensions (at most 7)");
      need(ndims, "dimensions");
      std::size_t elements = 1;
      for (int k = 0; k < ndims; ++k) {
        parameter.dimensions.push_back(d.u8(p + k));
        elements *= parameter.dimensions.back();
      }
      p += ndims;
      const std::size_t width = static_cast<std::size_t>(std::abs(parameter.type));
      need(elements * width + 1, "data");
      if (parameter.type == -1) {
        const std::size_t string_length = ndims == 0 ? 1 : parameter.dimensions[0];
        const std::size_t strings = string_length == 0 ? 0 : elements / string_length;
        for (std::size_t s = 0; s < strings; ++s)
          parameter.strings.push_back(trim(d.text(p + s * string_length, string_length)));
      } else {
        parameter.numbers.resize(elements);
        for (std::size_t e = 0; e < elements; ++e) {
          const std::size_t at = p + e * width;
          parameter.numbers[e] = parameter.type == 1   ? d.i8(at)
                                 : parameter.type == 2 ? d.i16(at)
                                                       : d.f32(at);
        }
      }
      p += elements * width;
      const std::size_t dlen = d.u8(p);
      if (p + 1 + dlen <= limit) parameter.description = trim(d.text(p + 1, dlen));
      pending.emplace_back(id, std::move(parameter));
    }
    if (next == 0) break;
    if (next < 0)
      throw InputError(location(source, 0, where) + "'" + name + "' points backwards (" +
                       std::to_string(next) + ")");
    pos = offset_pos + static_cast<std::size_t>(next);
  }
  for (auto& [id, parameter] : pending) {
    const auto group = group_names.find(id);
    parameter.group = group == group_names.end() ? "GROUP" + std::to_string(id) : group->second;
    parameters.add(std::move(parameter));
  }
  return parameters;
}

// Typed access to the parameters a reader needs, with messages naming GROUP:NAME.
class ParameterReader {
 public:
  ParameterReader(const C3dParameters& p, const std::string& source) : p_(p), source_(source) {}
  const C3dParameter* find(const std::string& group, const std::string& name) const {
    return p_.find(group, name);
  }
  std::string field(const std::string& group, const std::string& name) const {
    return group + ":" + name;
  }
  const C3dParameter& require(const std::string& group, const std::string& name) const {
    const C3dParameter* q = p_.find(group, name);
    if (!q) throw InputError(location(source_, 0, field(group, name)) + "missing parameter");
    return *q;
  }
  const C3dParameter& numeric(const std::string& group, const std::string& name,
                              std::size_t at_least) const {
    const C3dParameter& q = require(group, name);
    if (q.type == -1)
      throw InputError(location(source_, 0, field(group, name)) + "is text, expected numbers");
    if (q.numbers.size() < at_least)
      throw InputError(location(source_, 0, field(group, name)) + "has " +
                       std::to_string(q.numbers.size()) + " values, needs " +
                       std::to_string(at_least));
    return q;
  }
  double number(const std::string& group, const std::string& name) const {
    return numeric(group, name, 1).numbers[0];
  }
  // A 16-bit count read unsigned (C3D counts above 32767 are stored as negative int16).
  long count(const std::string& group, const std::string& name) const {
    const C3dParameter& q = numeric(group, name, 1);
    const double v = q.numbers[0];
    if (q.type == 2 && v < 0) return static_cast<long>(v) + 65536;
    if (q.type == 1 && v < 0) return static_cast<long>(v) + 256;
    // Up to C3D's unsigned 32-bit frame numbers; a larger float would overflow the conversion.
    if (!(v >= 0) || v != std::floor(v) || v > 4294967295.0)
      throw InputError(location(source_, 0, field(group, name)) + "is not a count");
    return static_cast<long>(v);
  }
  // NAME, NAME2, NAME3 ... concatenated (C3D's continuation of arrays past 255 entries).
  std::vector<std::string> strings(const std::string& group, const std::string& name) const {
    std::vector<std::string> out;
    for (int k = 1;; ++k) {
      const C3dParameter* q = p_.find(group, k == 1 ? name : name + std::to_string(k));
      if (!q) break;
      out.insert(out.end(), q->strings.begin(), q->strings.end());
    }
    return out;
  }
  std::vector<double> numbers(const std::string& group, const std::string& name) const {
    std::vector<double> out;
    for (int k = 1;; ++k) {
      const C3dParameter* q = p_.find(group, k == 1 ? name : name + std::to_string(k));
      if (!q) break;
      out.insert(out.end(), q->numbers.begin(), q->numbers.end());
    }
    return out;
  }

 private:
  const C3dParameters& p_;
  const std::string& source_;
};

// The frame count by c3d.org's rules; first frame number from the header (or TRIAL).
void frame_range(const ParameterReader& p, const Header& h, long& first, long& frames) {
  first = h.first_frame;
  if (!p.find("POINT", "FRAMES")) {
    frames = static_cast<long>(h.last_frame) - h.first_frame + 1;
    return;
  }
  frames = p.count("POINT", "FRAMES");
  if (frames != 65535) return;
  const C3dParameter* start = p.find("TRIAL", "ACTUAL_START_FIELD");
  const C3dParameter* end = p.find("TRIAL", "ACTUAL_END_FIELD");
  auto field = [](const C3dParameter& q) {
    const auto word = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<std::uint16_t>(
          static_cast<std::int16_t>(i < q.numbers.size() ? q.numbers[i] : 0)));
    };
    return static_cast<long>(word(0) | (word(1) << 16));
  };
  if (p.find("POINT", "LONG_FRAMES")) {
    frames = static_cast<long>(std::lround(p.number("POINT", "LONG_FRAMES")));
  } else if (start && end && start->type == 2 && end->type == 2) {
    first = field(*start);
    frames = field(*end) - first + 1;
  }
}

enum class UnitKind { Force, Moment, Other };

// SI factor of an analog unit; `si` gets the SI unit name.
double analog_si_factor(const std::string& unit, std::string& si, UnitKind& kind) {
  std::string u;
  for (char c : unit)
    if (c != ' ') u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  struct Entry {
    const char* name;
    double factor;
    const char* si;
    UnitKind kind;
  };
  static const Entry table[] = {
      {"n", 1.0, "N", UnitKind::Force},
      {"kn", 1e3, "N", UnitKind::Force},
      {"lbf", 4.4482216152605, "N", UnitKind::Force},
      {"nmm", 1e-3, "N.m", UnitKind::Moment},
      {"n.mm", 1e-3, "N.m", UnitKind::Moment},
      {"n*mm", 1e-3, "N.m", UnitKind::Moment},
      {"n-mm", 1e-3, "N.m", UnitKind::Moment},
      {"nm", 1.0, "N.m", UnitKind::Moment},
      {"n.m", 1.0, "N.m", UnitKind::Moment},
      {"n*m", 1.0, "N.m", UnitKind::Moment},
      {"n-m", 1.0, "N.m", UnitKind::Moment},
      {"knm", 1e3, "N.m", UnitKind::Moment},
      {"kn.m", 1e3, "N.m", UnitKind::Moment},
      {"v", 1.0, "V", UnitKind::Other},
      {"mv", 1e-3, "V", UnitKind::Other},
      {"uv", 1e-6, "V", UnitKind::Other},
      {"mm", 1e-3, "m", UnitKind::Other},
      {"cm", 1e-2, "m", UnitKind::Other},
      {"m", 1.0, "m", UnitKind::Other},
  };
  for (const Entry& e : table)
    if (u == e.name) {
      si = e.si;
      kind = e.kind;
      return e.factor;
    }
  si = unit;
  kind = UnitKind::Other;
  return 1.0;
}

Eigen::Matrix3d plate_axes(const std::array<Eigen::Vector3d, 4>& c, const std::string& source,
                           const std::string& plate) {
  const Eigen::Vector3d x = (c[0] - c[1]) + (c[3] - c[2]);
  const Eigen::Vector3d y = (c[0] - c[3]) + (c[1] - c[2]);
  const Eigen::Vector3d z = x.cross(y);
  if (!(x.norm() > 0.0) || !(z.norm() > 1e-6 * x.squaredNorm()))
    throw InputError(location(source, 0, "FORCE_PLATFORM:CORNERS") + plate +
                     ": the corners do not span a plane");
  Eigen::Matrix3d r;
  r.col(0) = x.normalized();
  r.col(2) = z.normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  return r;
}

// Vicon's subject prefixes ("JW:RHeel" -> "RHeel"; SUBJECTS:USES_PREFIXES = 1 and
// SUBJECTS:LABEL_PREFIXES), kept when stripping would make two labels equal.
void strip_prefixes(const ParameterReader& p, std::vector<std::string>& names) {
  const C3dParameter* uses = p.find("SUBJECTS", "USES_PREFIXES");
  if (!uses || uses->numbers.empty() || uses->numbers[0] != 1) return;
  const std::vector<std::string> prefixes = p.strings("SUBJECTS", "LABEL_PREFIXES");
  std::vector<std::string> stripped = names;
  for (std::string& name : stripped)
    for (const std::string& prefix : prefixes)
      if (!prefix.empty() && name.rfind(prefix, 0) == 0) {
        name = name.substr(prefix.size());
        break;
      }
  std::vector<std::string> sorted = stripped;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) names = stripped;
}

// Whether the plate's samples are the reaction on the subject (F_z < 0 in plate axes under load).
bool holds_reaction(const ForcePlateRecord& plate) {
  double peak = 0.0;
  for (const Eigen::Vector3d& f : plate.force_N) peak = std::max(peak, std::abs(f.z()));
  const double threshold = std::max(20.0, 0.05 * peak);
  double sum = 0.0;
  for (const Eigen::Vector3d& f : plate.force_N)
    if (std::abs(f.z()) > threshold) sum += f.z();
  return sum < 0.0;
}

void read_plates(const ParameterReader& p, const C3dReadOptions& options,
                 double metres_per_point_unit, const AnalogChannels& analog,
                 MotionCaptureTrial& trial, const std::string& source) {
  if (!p.find("FORCE_PLATFORM", "USED")) return;
  const long used = p.count("FORCE_PLATFORM", "USED");
  if (used == 0) return;
  const C3dParameter& type = p.numeric("FORCE_PLATFORM", "TYPE", used);
  const C3dParameter& corners = p.numeric("FORCE_PLATFORM", "CORNERS", 12 * used);
  const C3dParameter& origin = p.numeric("FORCE_PLATFORM", "ORIGIN", 3 * used);
  const C3dParameter& channel = p.numeric("FORCE_PLATFORM", "CHANNEL", 1);
  const int per_plate = channel.dimensions.empty() ? 1 : channel.dimensions[0];
  if (channel.numbers.size() < static_cast<std::size_t>(per_plate * used))
    throw InputError(location(source, 0, "FORCE_PLATFORM:CHANNEL") + "has " +
                     std::to_string(channel.numbers.size()) + " values for " +
                     std::to_string(used) + " plates of " + std::to_string(per_plate));
  const C3dParameter* cal = p.find("FORCE_PLATFORM", "CAL_MATRIX");
  const int n = analog.sample_count();
  for (long k = 0; k < used; ++k) {
    ForcePlateRecord plate;
    plate.name = "FP" + std::to_string(k + 1);
    plate.type = static_cast<int>(type.numbers[k]);
    const std::string field =
        "FORCE_PLATFORM " + plate.name + " (TYPE " + std::to_string(plate.type) + ")";
    const int needed = plate.type == 3 ? 8 : 6;
    if (plate.type != 2 && plate.type != 3 && plate.type != 4)
      throw InputError(location(source, 0, "FORCE_PLATFORM:TYPE") + plate.name + " is type " +
                       std::to_string(plate.type) + "; types 2, 3 and 4 are supported");
    if (per_plate < needed)
      throw InputError(location(source, 0, "FORCE_PLATFORM:CHANNEL") + field + " needs " +
                       std::to_string(needed) + " channels, CHANNEL has " +
                       std::to_string(per_plate) + " per plate");
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < 3; ++i)
        plate.corners_m[c][i] = corners.numbers[12 * k + 3 * c + i] * metres_per_point_unit;
    for (int i = 0; i < 3; ++i)
      plate.origin_m[i] = origin.numbers[3 * k + i] * metres_per_point_unit;
    plate.plate_to_lab = plate_axes(plate.corners_m, source, plate.name);
    plate.rate_hz = analog.rate_hz;
    plate.first_time_s = analog.first_time_s;
    std::vector<const std::vector<double>*> ch(needed);
    std::vector<std::string> units(needed);
    for (int c = 0; c < needed; ++c) {
      const double number = channel.numbers[per_plate * k + c];
      if (!(number >= 1 && number <= static_cast<double>(analog.names.size())))
        throw InputError(location(source, 0, "FORCE_PLATFORM:CHANNEL") + field + " channel " +
                         std::to_string(c + 1) + " is analog channel " +
                         std::to_string(static_cast<long>(number)) + ", outside 1.." +
                         std::to_string(analog.names.size()) + " (ANALOG:USED)");
      ch[c] = &analog.values[static_cast<std::size_t>(number) - 1];
      units[c] = analog.units[static_cast<std::size_t>(number) - 1];
    }
    // Factor that turns an SI-converted analog channel into N or N m (see c3d_file.hpp).
    auto factor = [&](int c, UnitKind want) {
      if (units[c].empty()) return want == UnitKind::Moment ? metres_per_point_unit : 1.0;
      if ((want == UnitKind::Force && units[c] == "N") ||
          (want == UnitKind::Moment && units[c] == "N.m"))
        return 1.0;
      throw InputError(location(source, 0, "ANALOG:UNITS") + field + " channel " +
                       std::to_string(c + 1) + " is in '" + units[c] + "', expected " +
                       (want == UnitKind::Force ? "a force unit (N)" : "a moment unit (N.mm)"));
    };
    plate.force_N.resize(n);
    plate.moment_Nm.resize(n);
    if (plate.type == 2) {
      double f[6];
      for (int c = 0; c < 6; ++c) f[c] = factor(c, c < 3 ? UnitKind::Force : UnitKind::Moment);
      for (int s = 0; s < n; ++s) {
        plate.force_N[s] = {(*ch[0])[s] * f[0], (*ch[1])[s] * f[1], (*ch[2])[s] * f[2]};
        plate.moment_Nm[s] = {(*ch[3])[s] * f[3], (*ch[4])[s] * f[4], (*ch[5])[s] * f[5]};
      }
    } else if (plate.type == 4) {
      if (!cal || cal->numbers.size() < static_cast<std::size_t>(36 * (k + 1)))
        throw InputError(location(source, 0, "FORCE_PLATFORM:CAL_MATRIX") + field +
                         " needs a 6 x 6 calibration matrix per plate");
      // Stored by columns (CAL_MATRIX(1,2,k) is row 1, column 2), as Eigen's default.
      const Eigen::Matrix<double, 6, 6> m =
          Eigen::Map<const Eigen::Matrix<double, 6, 6>>(cal->numbers.data() + 36 * k);
      Eigen::Matrix<double, 6, 1> v;
      for (int s = 0; s < n; ++s) {
        for (int c = 0; c < 6; ++c) v[c] = (*ch[c])[s];
        const Eigen::Matrix<double, 6, 1> load = m * v;
        plate.force_N[s] = load.head<3>();
        plate.moment_Nm[s] = load.tail<3>() * metres_per_point_unit;
      }
    } else {  // type 3: Kistler, sensors at (+-a, +-b) in the sensor plane
      double f[8];
      for (int c = 0; c < 8; ++c) f[c] = factor(c, UnitKind::Force);
      const double a = plate.origin_m.x(), b = plate.origin_m.y();
      for (int s = 0; s < n; ++s) {
        double v[8];
        for (int c = 0; c < 8; ++c) v[c] = (*ch[c])[s] * f[c];
        const double fx12 = v[0], fx34 = v[1], fy14 = v[2], fy23 = v[3];
        const double fz1 = v[4], fz2 = v[5], fz3 = v[6], fz4 = v[7];
        plate.force_N[s] = {fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4};
        plate.moment_Nm[s] = {b * (fz1 + fz2 - fz3 - fz4), a * (-fz1 + fz2 + fz3 - fz4),
                              b * (-fx12 + fx34) + a * (fy14 - fy23)};
      }
      plate.origin_m = Eigen::Vector3d(0.0, 0.0, plate.origin_m.z());
    }
    plate.file_holds_reaction =
        options.plate_sign == PlateLoadSign::OnSubject ||
        (options.plate_sign == PlateLoadSign::Detect && holds_reaction(plate));
    if (plate.file_holds_reaction)
      for (int s = 0; s < n; ++s) {
        plate.force_N[s] = -plate.force_N[s];
        plate.moment_Nm[s] = -plate.moment_Nm[s];
      }
    trial.plates.push_back(std::move(plate));
  }
  // Up is minus the plates' z (C3D plate z points down into the plate).
  const Eigen::Vector3d up = -trial.plates.front().plate_to_lab.col(2);
  up.cwiseAbs().maxCoeff(&trial.vertical_axis);
}

}  // namespace

const char* processor_name(C3dProcessor processor) {
  switch (processor) {
    case C3dProcessor::Intel:
      return "Intel";
    case C3dProcessor::Dec:
      return "DEC";
    case C3dProcessor::Mips:
      return "MIPS";
  }
  return "?";
}

const C3dParameter* C3dParameters::find(const std::string& group, const std::string& name) const {
  const auto it = parameters_.find(upper(group) + ":" + upper(name));
  return it == parameters_.end() ? nullptr : &it->second;
}

bool C3dParameters::has_group(const std::string& group) const {
  return groups_.count(upper(group)) > 0;
}

void C3dParameters::add_group(const std::string& group, const std::string& description) {
  groups_[upper(group)] = description;
}

void C3dParameters::add(C3dParameter parameter) {
  const std::string key = upper(parameter.group) + ":" + upper(parameter.name);
  parameters_[key] = std::move(parameter);
}

double metres_per_unit(const std::string& unit) {
  const std::string u = upper(trim(unit));
  if (u == "MM") return 1e-3;
  if (u == "CM") return 1e-2;
  if (u == "M") return 1.0;
  if (u == "IN" || u == "INCH" || u == "INCHES") return 0.0254;
  return 0.0;
}

C3dContents parse_c3d(const std::string& bytes, const std::string& source,
                      const C3dReadOptions& options) {
  Decoder d(bytes, source);
  d.need(0, kBlock, "header");
  const int parameter_block = d.u8(0);
  if (d.u8(1) != 0x50)
    throw InputError(location(source, 0, "header byte 2") + "is " + std::to_string(d.u8(1)) +
                     ", not the C3D key 80 (0x50): not a C3D file");
  if (parameter_block < 2)
    throw InputError(location(source, 0, "parameter-block pointer (header byte 1)") + "is " +
                     std::to_string(parameter_block) +
                     "; the parameter section starts at block 2 "
                     "or later");
  const std::size_t base = static_cast<std::size_t>(parameter_block - 1) * kBlock;
  if (base + 4 > bytes.size())
    throw InputError(location(source, 0, "parameter-block pointer (header byte 1)") +
                     "points to block " + std::to_string(parameter_block) +
                     ", past the end of the file (truncated?)");
  const int processor = d.u8(base + 3);
  if (processor < 84 || processor > 86)
    throw InputError(location(source, 0, "processor type (parameter byte 4)") + "is " +
                     std::to_string(processor) +
                     ", expected 84 (Intel), 85 (DEC) or 86 (MIPS); or the parameter-block "
                     "pointer (header byte 1 = " +
                     std::to_string(parameter_block) + ") is wrong");
  C3dContents out;
  out.format.processor = static_cast<C3dProcessor>(processor);
  d.set_processor(out.format.processor);
  const Header h = read_header(d);
  out.parameters = read_parameters(d, base, source);
  const ParameterReader p(out.parameters, source);
  if (!out.parameters.has_group("POINT"))
    throw InputError(location(source, 0, "POINT") +
                     "parameter group missing (is the parameter-block pointer, header byte 1 = " +
                     std::to_string(parameter_block) + ", right?)");

  // Layout of the data section.
  const long points = p.count("POINT", "USED");
  const double scale = p.find("POINT", "SCALE") ? p.number("POINT", "SCALE") : h.scale;
  const double rate = p.number("POINT", "RATE");
  if (!(rate > 0.0))
    throw InputError(location(source, 0, "POINT:RATE") + "is " + std::to_string(rate) +
                     ", not a positive frame rate");
  if (!(scale != 0.0) || !std::isfinite(scale))
    throw InputError(location(source, 0, "POINT:SCALE") + "is zero or not finite");
  long data_start = p.find("POINT", "DATA_START") ? p.count("POINT", "DATA_START") : h.data_start;
  if (data_start == 0) data_start = h.data_start;
  long first_frame = 0, frames = 0;
  frame_range(p, h, first_frame, frames);
  if (frames < 0) throw InputError(location(source, 0, "POINT:FRAMES") + "negative frame count");
  const std::string units = p.find("POINT", "UNITS") && !p.require("POINT", "UNITS").strings.empty()
                                ? p.require("POINT", "UNITS").strings[0]
                                : "mm";
  const double to_m = metres_per_unit(units);
  if (to_m == 0.0)
    throw InputError(location(source, 0, "POINT:UNITS") + "'" + units +
                     "' is not a length unit (mm, cm, m, in)");
  out.format.float_data = scale < 0.0;
  out.format.point_scale = scale;
  out.format.point_units = units;

  long channels = p.find("ANALOG", "USED") ? p.count("ANALOG", "USED") : 0;
  int per_frame = 0;
  double analog_rate = rate;
  if (channels > 0) {
    analog_rate = p.find("ANALOG", "RATE") ? p.number("ANALOG", "RATE") : 0.0;
    const double ratio = analog_rate / rate;
    if (!(analog_rate > 0.0) || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      throw InputError(location(source, 0, "ANALOG:RATE") + std::to_string(analog_rate) +
                       " Hz is not a whole multiple of POINT:RATE " + std::to_string(rate) + " Hz");
    per_frame = static_cast<int>(std::lround(ratio));
    if (h.analog_per_frame != 0 && h.analog_per_frame != channels * per_frame)
      throw InputError(location(source, 0, "ANALOG:USED") + std::to_string(channels) +
                       " channels x " + std::to_string(per_frame) +
                       " samples per frame disagree with header word 3 (" +
                       std::to_string(h.analog_per_frame) + " analog values per frame)");
  }
  out.format.analog_samples_per_frame = per_frame;
  const std::size_t word = out.format.float_data ? 4 : 2;
  const std::size_t frame_bytes = (points * 4 + channels * per_frame) * word;
  if (data_start < 2)
    throw InputError(location(source, 0, "POINT:DATA_START") + "is " + std::to_string(data_start) +
                     ", before the parameter section");
  const std::size_t data = static_cast<std::size_t>(data_start - 1) * kBlock;
  if (frames > 0 && data + frames * frame_bytes > bytes.size()) {
    const long complete =
        data > bytes.size() ? 0 : static_cast<long>((bytes.size() - data) / frame_bytes);
    throw InputError(
        location(source, 0, "data section") + "file truncated: " + std::to_string(frames) +
        " frames announced (POINT:FRAMES), " + std::to_string(complete) + " complete in the file");
  }

  // Markers.
  MotionCaptureTrial& trial = out.trial;
  trial.source = source;
  MarkerTrajectories& m = trial.markers;
  m.source = source;
  m.rate_hz = rate;
  m.first_frame = static_cast<int>(first_frame);
  m.first_time_s = (first_frame - 1) / rate;
  m.names = p.strings("POINT", "LABELS");
  m.names.resize(points);
  for (long i = 0; i < points; ++i)
    if (m.names[i].empty()) m.names[i] = "POINT" + std::to_string(i + 1);
  if (options.strip_subject_prefixes) strip_prefixes(p, m.names);
  m.positions.assign(points, std::vector<Eigen::Vector3d>(frames));
  m.residuals.assign(points, std::vector<double>(frames));
  const double abs_scale = std::abs(scale);
  const double coordinate_scale = (out.format.float_data ? 1.0 : abs_scale) * to_m;
  const Eigen::Vector3d gap = Eigen::Vector3d::Constant(kNaN);
  for (long f = 0; f < frames; ++f) {
    const std::size_t frame = data + f * frame_bytes;
    for (long i = 0; i < points; ++i) {
      const std::size_t at = frame + i * 4 * word;
      Eigen::Vector3d x;
      long fourth;
      if (out.format.float_data) {
        x = {d.f32(at), d.f32(at + 4), d.f32(at + 8)};
        // The float of the integer files' 16-bit word: negative, NaN, or 32768-65535 (the sign
        // bit of the word set) mark a gap; beyond 65535 it is no 16-bit word (and converting it
        // to an integer would overflow).
        const double w = d.f32(at + 12);
        if (w > 65535.0)
          throw InputError(location(source, 0, "POINT data") + "frame " +
                           std::to_string(first_frame + f) + ", point '" + m.names[i] +
                           "': word 4 (residual and camera mask) is " + format_significant(w, 6) +
                           ", not a 16-bit value");
        fourth = std::isfinite(w) && w >= 0.0 && w < 32768.0 ? static_cast<long>(w) : -1;
      } else {
        x = {double(d.i16(at)), double(d.i16(at + 2)), double(d.i16(at + 4))};
        fourth = d.i16(at + 6);
      }
      if (fourth < 0 || !x.allFinite()) {
        m.positions[i][f] = gap;
        m.residuals[i][f] = kNaN;
      } else {
        m.positions[i][f] = x * coordinate_scale;
        m.residuals[i][f] = static_cast<double>(fourth & 0xFF) * abs_scale * to_m;
      }
    }
  }

  // Analog channels.
  AnalogChannels& a = trial.analog;
  a.rate_hz = analog_rate;
  a.first_time_s = m.first_time_s;
  if (channels > 0) {
    a.names = p.strings("ANALOG", "LABELS");
    a.names.resize(channels);
    for (long c = 0; c < channels; ++c)
      if (a.names[c].empty()) a.names[c] = "ANALOG" + std::to_string(c + 1);
    std::vector<double> scales = p.numbers("ANALOG", "SCALE");
    std::vector<double> offsets = p.numbers("ANALOG", "OFFSET");
    std::vector<std::string> unit_names = p.strings("ANALOG", "UNITS");
    if (scales.size() < static_cast<std::size_t>(channels))
      throw InputError(location(source, 0, "ANALOG:SCALE") + "has " +
                       std::to_string(scales.size()) + " values for " + std::to_string(channels) +
                       " channels (ANALOG:USED)");
    if (offsets.size() < static_cast<std::size_t>(channels))
      throw InputError(location(source, 0, "ANALOG:OFFSET") + "has " +
                       std::to_string(offsets.size()) + " values for " + std::to_string(channels) +
                       " channels (ANALOG:USED)");
    const double gen_scale = p.find("ANALOG", "GEN_SCALE") ? p.number("ANALOG", "GEN_SCALE") : 1.0;
    bool unsigned_data = false;
    if (const C3dParameter* fmt = p.find("ANALOG", "FORMAT"); fmt && !fmt->strings.empty())
      unsigned_data = upper(fmt->strings[0]) == "UNSIGNED";
    unit_names.resize(channels);
    std::vector<double> factor(channels);
    a.units.resize(channels);
    for (long c = 0; c < channels; ++c) {
      UnitKind kind;
      factor[c] = unit_names[c].empty() ? 1.0 : analog_si_factor(unit_names[c], a.units[c], kind);
      // Offsets of unsigned data are unsigned too (stored as int16).
      if (unsigned_data && offsets[c] < 0) offsets[c] += 65536.0;
      factor[c] *= scales[c] * gen_scale;
    }
    const long samples = frames * per_frame;
    a.values.assign(channels, std::vector<double>(samples));
    for (long f = 0; f < frames; ++f) {
      const std::size_t block = data + f * frame_bytes + points * 4 * word;
      for (int s = 0; s < per_frame; ++s)
        for (long c = 0; c < channels; ++c) {
          const std::size_t at = block + (s * channels + c) * word;
          const double raw = out.format.float_data ? d.f32(at)
                             : unsigned_data       ? double(d.u16(at))
                                                   : double(d.i16(at));
          a.values[c][f * per_frame + s] = (raw - offsets[c]) * factor[c];
        }
    }
  }
  read_plates(p, options, to_m, a, trial, source);
  return out;
}

C3dContents read_c3d_file(const std::string& path, const C3dReadOptions& options) {
  return parse_c3d(read_binary_file(path), path, options);
}

MotionCaptureTrial read_c3d(const std::string& path, const C3dReadOptions& options) {
  return read_c3d_file(path, options).trial;
}

}  // namespace jointload::kin
