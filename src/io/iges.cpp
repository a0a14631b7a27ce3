#include "swept/io/iges.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "exact_output.h"
#include "swept/curve/knot_vector.h"
#include "swept/version.h"

namespace swept {

std::string igesReal(double v) {
    std::string out;
    detail::appendReal(out, v, 'D');
    return out;
}

namespace {

/// Text as a record may hold it: control characters (0x00-0x1F, 0x7F) as
/// \xNN and a backslash as \\, every other byte as it is.
std::string recordText(std::string_view text) {
    static const char kHex[] = "0123456789abcdef";
    std::string bytes;
    for (const char c : text) {
        const auto b = static_cast<unsigned char>(c);
        if (b < 0x20 || b == 0x7F) {
            bytes += "\\x";
            bytes += kHex[b >> 4];
            bytes += kHex[b & 0xF];
        } else {
            if (c == '\\') bytes += '\\';
            bytes += c;
        }
    }
    return bytes;
}

}  // namespace

std::string hollerith(std::string_view text) {
    const std::string bytes = recordText(text);
    return std::to_string(bytes.size()) + "H" + bytes;
}

namespace {

/// The sections' records as they are built: 80 columns, the last eight
/// the section letter and the sequence number within the section.
class IgesRecords {
public:
    /// One record of `section` holding `content` (at most 72 columns),
    /// padded with blanks.
    void record(std::string_view content, char section) {
        std::string line(content);
        line.resize(72, ' ');
        int& n = count(section);
        char tail[16];
        std::snprintf(tail, sizeof tail, "%c%07d", section, ++n);
        text_ += line + tail + "\n";
    }

    /// Free-format parameters (each with its delimiter) filled into records
    /// of `width` columns: a parameter moves to the next record when it
    /// does not fit, and only one longer than a record (a long Hollerith
    /// string) is split. Returns the number of records; each ends with
    /// `suffix` (the Parameter Data's DE pointer) before the letter.
    int fill(const std::vector<std::string>& parameters, std::size_t width, char section,
             std::string_view suffix = {}) {
        int records = 0;
        std::string line;
        auto emit = [&] {
            line.resize(width, ' ');
            record(line + std::string(suffix), section);
            line.clear();
            ++records;
        };
        for (const std::string& p : parameters) {
            if (line.size() + p.size() > width && !line.empty()) emit();
            for (std::size_t at = 0; at < p.size();) {
                const std::size_t take = std::min(width - line.size(), p.size() - at);
                line.append(p, at, take);
                at += take;
                if (line.size() == width && at < p.size()) emit();
            }
        }
        if (!line.empty() || records == 0) emit();
        return records;
    }

    int& count(char section) {
        switch (section) {
            case 'S':
                return start_;
            case 'G':
                return global_;
            case 'D':
                return directory_;
            default:
                return parameters_;
        }
    }
    const std::string& text() const noexcept { return text_; }

private:
    std::string text_;
    int start_ = 0, global_ = 0, directory_ = 0, parameters_ = 0;
};

/// One entity: its Directory Entry fields and its parameters.
struct IgesEntity {
    int type = 126;
    int form = 0;
    std::string status = "00000000";
    std::string label;  // at most 8 characters
    std::vector<std::string> parameters;
};

std::string integer(std::size_t n) { return std::to_string(n); }

/// The entity label: the name's first 8 printable ASCII characters, the
/// others (and blanks, which would read as padding) as '_'.
std::string labelOf(std::string_view name) {
    std::string label;
    for (const char c : name.substr(0, 8)) label += (c > 0x20 && c < 0x7F) ? c : '_';
    return label;
}

void addReals(std::vector<std::string>& to, const std::vector<double>& values) {
    for (const double v : values) to.push_back(igesReal(v));
}

/// The full knot vector, the knots that count as one (the STEP writer's
/// multiplicities) as one value.
void addKnots(std::vector<std::string>& to, const std::vector<double>& U) { addReals(to, snapKnots(U)); }

/// A Hollerith string, or nothing (the field's default) for "".
std::string optionalHollerith(std::string_view text) { return text.empty() ? std::string() : hollerith(text); }

IgesEntity curveEntity(const Nurbs& c) {
    IgesEntity e;
    e.type = 126;
    const std::optional<Vec3> plane = detail::planeOf(c.points);
    std::vector<std::string>& p = e.parameters;
    p = {"126",
         integer(c.points.size() - 1),
         integer(static_cast<std::size_t>(c.degree)),
         plane ? "1" : "0",
         detail::endsMeet(c) ? "1" : "0",
         weightsAreEqual(c.weights) ? "1" : "0",
         "0"};
    addKnots(p, c.knots);
    addReals(p, c.weights);
    for (const Point3& q : c.points) addReals(p, {q.x, q.y, q.z});
    const Interval d = c.domain();
    const Vec3 n = plane.value_or(Vec3{0.0});
    addReals(p, {d.lo, d.hi, n.x, n.y, n.z});
    return e;
}

IgesEntity surfaceEntity(const NurbsSurface& s) {
    IgesEntity e;
    e.type = 128;
    const std::vector<double> weights = detail::weightsOf(s);
    std::vector<std::string>& p = e.parameters;
    p = {"128",
         integer(s.countU() - 1),
         integer(s.countV() - 1),
         integer(static_cast<std::size_t>(s.degreeU)),
         integer(static_cast<std::size_t>(s.degreeV)),
         detail::closesIn(s, SurfaceDirection::U) ? "1" : "0",
         detail::closesIn(s, SurfaceDirection::V) ? "1" : "0",
         weightsAreEqual(weights) ? "1" : "0",
         "0",
         "0"};
    addKnots(p, s.knotsU);
    addKnots(p, s.knotsV);
    // W(i, j) and P(i, j) with i (along u) running fastest.
    for (std::size_t j = 0; j < s.countV(); ++j)
        for (std::size_t i = 0; i < s.countU(); ++i) p.push_back(igesReal(weights[i * s.countV() + j]));
    for (std::size_t j = 0; j < s.countV(); ++j)
        for (std::size_t i = 0; i < s.countU(); ++i) {
            const Point3& q = s.point(i, j);
            addReals(p, {q.x, q.y, q.z});
        }
    addReals(p, {s.domainU().lo, s.domainU().hi, s.domainV().lo, s.domainV().hi});
    return e;
}

/// The units flag and name of the Global section (IGES 5.3, Table 3).
std::pair<int, const char*> unitsOf(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Micron:
            return {9, "UM"};
        case LengthUnit::Inch:
            return {1, "IN"};
        case LengthUnit::Foot:
            return {4, "FT"};
        case LengthUnit::Metre:
            return {6, "M"};
        case LengthUnit::Centimetre:
            return {10, "CM"};
        case LengthUnit::Millimetre:
            break;
    }
    return {2, "MM"};
}

}  // namespace

bool writeIges(std::ostream& out, Span<const ExactForm> objects, const IgesOptions& options) {
    // The entities, each geometric one followed by its name's property.
    std::vector<IgesEntity> entities;
    double largest = 0.0;
    auto addNamed = [&](IgesEntity e, const std::string& name) {
        const std::size_t nameDirectory = 2 * (entities.size() + 1) + 1;  // the DE of the 406 after it
        e.label = labelOf(name);
        if (!name.empty()) e.parameters.insert(e.parameters.end(), {"0", "1", integer(nameDirectory)});
        entities.push_back(std::move(e));
        if (name.empty()) return;
        IgesEntity property;
        property.type = 406;
        property.form = 15;
        property.status = "00010000";  // physically dependent on its entity
        property.parameters = {"406", "1", hollerith(name)};
        entities.push_back(std::move(property));
    };
    for (const ExactForm& o : objects) {
        if (!o.exists()) continue;
        for (const Nurbs& c : o.curves) {
            for (const Point3& p : c.points) largest = std::max(largest, maxAbs(p));
            addNamed(curveEntity(c), o.name);
        }
        for (const NurbsSurface& s : o.surfaces) {
            for (const Point3& p : s.points) largest = std::max(largest, maxAbs(p));
            addNamed(surfaceEntity(s), o.name);
        }
    }

    IgesRecords records;
    // Start: the description, 72 columns a record.
    const std::string start = recordText(options.description);
    for (std::size_t at = 0; at < start.size() || at == 0; at += 72)
        records.record(std::string_view(start).substr(std::min(at, start.size()), 72), 'S');
    // Global (IGES 5.3, §2.2.4.3), fields 1 to 25.
    const auto [unitsFlag, unitsName] = unitsOf(options.unit);
    const std::string date = optionalHollerith(options.timeStamp);
    const std::string system = hollerith("swept " SWEPT_VERSION_STRING);
    std::vector<std::string> global = {"1H,",
                                       "1H;",
                                       optionalHollerith(options.fileName),
                                       optionalHollerith(options.fileName),
                                       system,
                                       system,
                                       "32",
                                       "38",
                                       "6",
                                       "308",
                                       "15",
                                       optionalHollerith(options.fileName),
                                       "1.",
                                       integer(static_cast<std::size_t>(unitsFlag)),
                                       hollerith(unitsName),
                                       "1",
                                       "0.01",
                                       date,
                                       igesReal(options.resolution),
                                       igesReal(largest),
                                       "",
                                       "",
                                       "11",
                                       "0",
                                       date};
    for (std::size_t k = 0; k < global.size(); ++k) global[k] += k + 1 < global.size() ? "," : ";";
    records.fill(global, 72, 'G');
    // Parameter Data, while counting each entity's records for its Directory Entry.
    IgesRecords parameterRecords;
    std::vector<int> firstRecord, recordCount;
    for (std::size_t k = 0; k < entities.size(); ++k) {
        std::vector<std::string> parameters = entities[k].parameters;
        for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i] += i + 1 < parameters.size() ? "," : ";";
        char pointer[16];
        std::snprintf(pointer, sizeof pointer, "%8zu", 2 * k + 1);
        firstRecord.push_back(parameterRecords.count('P') + 1);
        recordCount.push_back(parameterRecords.fill(parameters, 64, 'P', pointer));
    }
    for (std::size_t k = 0; k < entities.size(); ++k) {
        const IgesEntity& e = entities[k];
        char line[96];
        std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d%8d%8d%8s", e.type, firstRecord[k], 0, 0, 0, 0, 0, 0,
                      e.status.c_str());
        records.record(line, 'D');
        std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8s%8s%8s%8d", e.type, 0, 0, recordCount[k], e.form, "", "",
                      e.label.c_str(), 0);
        records.record(line, 'D');
    }
    out << records.text() << parameterRecords.text();
    char terminate[80];
    std::snprintf(terminate, sizeof terminate, "S%7dG%7dD%7dP%7d", records.count('S'), records.count('G'),
                  records.count('D'), parameterRecords.count('P'));
    IgesRecords last;
    last.record(terminate, 'T');
    out << last.text();
    return static_cast<bool>(out);
}

}  // namespace swept
