#include "airport/apt_dat.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "scene/scene.h"

namespace tarmac {

namespace {

// Airport codes are upper case in the files; a user's "kbjc" means KBJC.
bool sameCode(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
        return std::toupper((unsigned char)x) == std::toupper((unsigned char)y);
    });
}

// Row codes (apt.dat 1100 specification, "Row codes").
constexpr int kLandAirport = 1, kSeaplaneBase = 16, kHeliport = 17;
constexpr int kRunway = 100, kHelipad = 102, kPavement = 110, kLinearFeature = 120, kBoundary = 130;
constexpr int kNodeFirst = 111, kNodeLast = 116;
constexpr int kMetadata = 1302, kEndOfFile = 99;
// Light codes on nodes start here; below it a code is a line type (specification, "Line
// and light types").
constexpr int kFirstLightCode = 100;

bool isAirportHeader(int code) { return code == kLandAirport || code == kSeaplaneBase || code == kHeliport; }

class Reader {
public:
    Reader(std::istream& in, const std::string& source) : in_(in), source_(source) {}

    // The next line split into whitespace-separated tokens; false at the end of the file.
    bool next() {
        if (!std::getline(in_, line_)) return false;
        ++lineNo_;
        if (!line_.empty() && line_.back() == '\r') line_.pop_back(); // CRLF files
        tokens_.clear();
        size_t i = 0;
        while (i < line_.size()) {
            while (i < line_.size() && (line_[i] == ' ' || line_[i] == '\t')) ++i;
            size_t j = i;
            while (j < line_.size() && line_[j] != ' ' && line_[j] != '\t') ++j;
            if (j > i) tokens_.emplace_back(line_.data() + i, j - i);
            i = j;
        }
        return true;
    }

    size_t size() const { return tokens_.size(); }
    std::string_view token(size_t i) const { return tokens_[i]; }
    int lineNo() const { return lineNo_; }
    const std::string& line() const { return line_; }
    // The text from token `i` to the end of the line (names with spaces).
    std::string rest(size_t i) const {
        if (i >= tokens_.size()) return {};
        return std::string(line_.substr(size_t(tokens_[i].data() - line_.data())));
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(source_ + ":" + std::to_string(lineNo_) + ": " + what);
    }

    // The row code: the first token as an integer, or -1 for a blank line.
    int code() const {
        if (tokens_.empty()) return -1;
        int v = 0;
        auto [p, ec] = std::from_chars(tokens_[0].data(), tokens_[0].data() + tokens_[0].size(), v);
        if (ec != std::errc() || p != tokens_[0].data() + tokens_[0].size() || v < 0)
            fail("row code '" + std::string(tokens_[0]) + "' is not a number");
        return v;
    }
    double number(size_t i, const char* what) const {
        double v = 0;
        std::string_view t = tokens_.at(i);
        auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v))
            fail(std::string(what) + " '" + std::string(t) + "' is not a number");
        return v;
    }
    int integer(size_t i, const char* what) const {
        int v = 0;
        std::string_view t = tokens_.at(i);
        auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || p != t.data() + t.size()) fail(std::string(what) + " '" + std::string(t) + "' is not an integer");
        return v;
    }
    void needFields(size_t lo, size_t hi, const char* row) const {
        if (tokens_.size() < lo || tokens_.size() > hi) {
            std::string want = lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
            fail(std::string(row) + " row needs " + want + " fields, has " + std::to_string(tokens_.size()));
        }
    }
    glm::dvec2 latLon(size_t i, const char* what) const {
        double lat = number(i, what), lon = number(i + 1, what);
        if (std::abs(lat) > 90) fail(std::string(what) + " latitude " + std::string(tokens_[i]) + " is outside -90 to 90");
        if (std::abs(lon) > 180) fail(std::string(what) + " longitude " + std::string(tokens_[i + 1]) + " is outside -180 to 180");
        return {lat, lon};
    }

private:
    std::istream& in_;
    const std::string& source_;
    std::string line_;
    std::vector<std::string_view> tokens_;
    int lineNo_ = 0;
};

// The header: `I` or `A` (byte order), then the version number and free text.
int readHeader(Reader& r) {
    if (!r.next()) r.fail("empty file (expected 'I' or 'A' on line 1)");
    std::string first = r.size() ? std::string(r.token(0)) : "";
    if (first.rfind("\xEF\xBB\xBF", 0) == 0) first = first.substr(3); // a UTF-8 byte order mark
    if (first != "I" && first != "A") r.fail("not an apt.dat file: line 1 must be 'I' or 'A'");
    if (!r.next() || r.size() == 0) r.fail("expected the apt.dat version number on line 2");
    int version = r.integer(0, "version");
    if (version < 850) r.fail("apt.dat version " + std::to_string(version) + " is not supported (850 and later are)");
    return version;
}

// One airport's rows, from just after its header to the row that ends it.
class AirportParser {
public:
    AirportParser(Reader& r, AptAirport& a) : r_(r), a_(a) {}

    // Returns false when the row ends the airport (another header, 99).
    bool row(int code) {
        if (code >= kNodeFirst && code <= kNodeLast) return node(code), true;
        if (chainOpen_) r_.fail("row " + std::to_string(code) + " inside a chain that started at line " +
                                std::to_string(chain_.row) + " and never ended (expected a 113-116 node first)");
        if (isAirportHeader(code) || code == kEndOfFile) return finishFeature(), false;
        switch (code) {
        case kRunway: finishFeature(), runway(); break;
        case kHelipad: finishFeature(), helipad(); break;
        case kPavement:
        case kLinearFeature:
        case kBoundary: finishFeature(), feature(code); break;
        case kMetadata: finishFeature(), metadata(); break;
        default: finishFeature(), ++a_.skippedRows[code]; break;
        }
        return true;
    }

    // At the end of the file.
    void end() {
        if (chainOpen_)
            r_.fail("the file ends inside a chain that started at line " + std::to_string(chain_.row) +
                    " (expected a 113-116 node)");
        finishFeature();
    }

private:
    void runway() {
        // 100 width surface shoulder smoothness centre-lights edge-lights distance-signs,
        // then per end: designator lat lon displaced-threshold blast-pad markings
        // approach-lights TDZ-lights REIL.
        r_.needFields(26, 26, "a 100 (runway)");
        AptRunway rw;
        rw.row = r_.lineNo();
        rw.width = r_.number(1, "runway width");
        if (!(rw.width > 0)) r_.fail("runway width must be positive");
        rw.surface = r_.integer(2, "runway surface");
        rw.shoulder = r_.integer(3, "runway shoulder");
        for (int e = 0; e < 2; ++e) {
            size_t b = 8 + 9 * size_t(e);
            AptRunwayEnd& end = rw.ends[e];
            end.designator = std::string(r_.token(b));
            end.pos = r_.latLon(b + 1, "runway end");
            end.displacedThreshold = r_.number(b + 3, "displaced threshold");
            end.blastPad = r_.number(b + 4, "blast pad length");
            if (end.displacedThreshold < 0 || end.blastPad < 0) r_.fail("runway end lengths must not be negative");
            end.markings = r_.integer(b + 5, "runway markings code");
        }
        if (rw.ends[0].pos == rw.ends[1].pos) r_.fail("runway ends are at the same place");
        a_.runways.push_back(rw);
    }

    void helipad() {
        // 102 designator lat lon heading length width surface markings shoulder smoothness
        // edge-lighting.
        r_.needFields(12, 12, "a 102 (helipad)");
        AptHelipad h;
        h.row = r_.lineNo();
        h.designator = std::string(r_.token(1));
        h.pos = r_.latLon(2, "helipad");
        h.heading = r_.number(4, "helipad heading");
        h.length = r_.number(5, "helipad length");
        h.width = r_.number(6, "helipad width");
        if (!(h.length > 0 && h.width > 0)) r_.fail("helipad length and width must be positive");
        if (!(std::abs(h.heading) <= 360)) r_.fail("helipad heading must be within 360 degrees");
        h.surface = r_.integer(7, "helipad surface");
        h.markings = r_.integer(8, "helipad markings code");
        a_.helipads.push_back(h);
    }

    void feature(int code) {
        AptFeature f;
        f.code = code;
        f.row = r_.lineNo();
        if (code == kPavement) {
            // 110 surface smoothness texture-heading [description]
            if (r_.size() < 4) r_.fail("a 110 (pavement) row needs surface, smoothness and texture heading");
            f.surface = r_.integer(1, "pavement surface");
            r_.number(2, "pavement smoothness");
            r_.number(3, "pavement texture heading");
            f.name = r_.rest(4);
        } else {
            f.name = r_.rest(1);
        }
        features_ = true;
        a_.features.push_back(f);
    }

    void metadata() {
        if (r_.size() < 3) return void(++a_.skippedRows[kMetadata]);
        std::string_view key = r_.token(1);
        if (key == "datum_lat" || key == "datum_lon") {
            double v = r_.number(2, std::string(key).c_str());
            if (std::abs(v) > (key == "datum_lat" ? 90 : 180)) r_.fail(std::string(key) + " is out of range");
            (key == "datum_lat" ? a_.datum.x : a_.datum.y) = v;
            (key == "datum_lat" ? haveLat_ : haveLon_) = true;
            a_.hasDatum = haveLat_ && haveLon_;
        } else if (key == "country") {
            a_.country = r_.rest(2);
        } else if (key == "region_code") {
            a_.regionCode = std::string(r_.token(2));
        } else {
            ++a_.skippedRows[kMetadata];
        }
    }

    // 111 lat lon [codes]; 112 lat lon ctl-lat ctl-lon [codes]; 113/114 the same, closing
    // the ring; 115/116 the same, ending an open chain. Codes: line types (< 100) and
    // lights (>= 100) in any order, up to 8 (WorldEditor keeps a set per node: each line
    // type is drawn, as it draws them).
    void node(int code) {
        if (!features_ || a_.features.empty()) r_.fail("node row " + std::to_string(code) + " outside a 110, 120 or 130 feature");
        bool curved = code == 112 || code == 114 || code == 116;
        size_t base = curved ? 5 : 3;
        r_.needFields(base, base + 8, ("a " + std::to_string(code) + " (node)").c_str());
        ++a_.features.back().nodeRecords;
        ++a_.nodeRecords;
        ++chainRecords_;
        AptNode n;
        n.row = r_.lineNo();
        n.pos = r_.latLon(1, "node");
        n.in = n.out = n.pos;
        if (curved) {
            n.out = r_.latLon(3, "control point");
            n.in = 2.0 * n.pos - n.out; // the incoming handle mirrors the stored (outgoing) one
        }
        bool haveLine = false, haveLight = false;
        for (size_t i = base; i < r_.size(); ++i) {
            int c = r_.integer(i, "line or light code");
            if (c < 0) r_.fail("line or light code must not be negative");
            if (c >= kFirstLightCode) {
                n.lightCode = c; // lights are counted, not drawn: the last one stands
                haveLight = true;
            } else if (c != 0 && std::find(n.lineCodes.begin(), n.lineCodes.end(), c) == n.lineCodes.end()) {
                n.lineCodes.push_back(c);
                haveLine = true;
            } else {
                haveLine = true; // 0 (no line) or a code repeated on the node: nothing more to draw
            }
        }
        if (!chainOpen_) {
            chain_ = AptChain{};
            chain_.row = n.row;
            chainOpen_ = true;
            chainRecords_ = 1, chainMerges_ = 0;
        }
        std::vector<AptNode>& nodes = chain_.nodes;
        if (!nodes.empty() && nodes.back().pos == n.pos) {
            // A split corner (112, 111, 112 at one place) or a repeated node: one node with
            // the first record's incoming handle and the last's outgoing handle and codes.
            AptNode& m = nodes.back();
            m.out = n.out;
            if (haveLine || haveLight) m.lineCodes = n.lineCodes, m.lightCode = n.lightCode;
            m.row = n.row;
            ++chainMerges_;
        } else {
            nodes.push_back(n);
        }
        if (code >= 113) {
            chain_.closed = code <= 114;
            AptFeature& f = a_.features.back();
            if (!chain_.closed && f.code != kLinearFeature)
                r_.fail("a " + std::to_string(f.code) + " ring must close with 113 or 114, not end with " + std::to_string(code));
            if (chain_.closed && nodes.size() > 1 && nodes.back().pos == nodes.front().pos) {
                // The ring repeats its first node at the end: the repeat's incoming handle
                // is the first node's.
                nodes.front().in = nodes.back().in;
                nodes.pop_back();
                ++chainMerges_;
            }
            if (nodes.size() >= (chain_.closed ? 3u : 2u)) {
                f.chains.push_back(std::move(chain_));
                a_.mergedRecords += chainMerges_;
            } else {
                ++a_.droppedChains;
                a_.droppedNodeRecords += chainRecords_;
            }
            chainOpen_ = false;
        }
    }

    void finishFeature() {
        if (features_ && !a_.features.empty() && a_.features.back().chains.empty()) {
            a_.features.pop_back();
            ++a_.emptyFeatures;
        }
        features_ = false;
    }

    Reader& r_;
    AptAirport& a_;
    AptChain chain_;
    bool chainOpen_ = false;
    int chainRecords_ = 0, chainMerges_ = 0;
    bool features_ = false; // the last row opened a feature that nodes may follow
    bool haveLat_ = false, haveLon_ = false;
};

// The airport code of a header row: `1 elevation deprecated deprecated ICAO name`.
std::string headerCode(const Reader& r) {
    if (r.size() < 5) r.fail("airport header needs elevation, two deprecated fields and the airport code");
    return std::string(r.token(4));
}

} // namespace

AptAirport readAptDat(std::istream& in, const std::string& source, const std::string& icao) {
    Reader r(in, source);
    int version = readHeader(r);
    std::vector<std::string> codes;
    while (r.next()) {
        int code = r.code();
        if (code == kEndOfFile) break;
        if (!isAirportHeader(code)) continue;
        std::string found = headerCode(r);
        codes.push_back(found);
        if (!sameCode(found, icao)) continue;
        AptAirport a;
        a.icao = found;
        a.name = r.rest(5);
        a.headerCode = code;
        a.version = version;
        a.row = r.lineNo();
        AirportParser parser(r, a);
        bool more = true;
        while (more && r.next())
            if (r.size() > 0) more = parser.row(r.code()); // blank lines separate airports
        if (more) parser.end();
        return a;
    }
    std::string message = source + ": no airport " + icao + " in the file (" + std::to_string(codes.size()) + " airports";
    std::vector<std::string> near = closestCodes(codes, icao, 5);
    for (size_t i = 0; i < near.size(); ++i) message += (i ? ", " : "; closest: ") + near[i];
    throw InputError(message + ")");
}

AptAirport readAptDatFile(const std::string& path, const std::string& icao) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the file");
    return readAptDat(in, path, icao);
}

std::vector<std::string> aptDatAirports(std::istream& in, const std::string& source) {
    Reader r(in, source);
    readHeader(r);
    std::vector<std::string> codes;
    while (r.next()) {
        int code = r.code();
        if (code == kEndOfFile) break;
        if (isAirportHeader(code)) codes.push_back(headerCode(r));
    }
    return codes;
}

std::vector<std::string> closestCodes(const std::vector<std::string>& codes, const std::string& icao, size_t count) {
    auto distance = [](const std::string& a, const std::string& b) {
        std::vector<size_t> row(b.size() + 1);
        for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (size_t i = 1; i <= a.size(); ++i) {
            size_t diag = row[0];
            row[0] = i;
            for (size_t j = 1; j <= b.size(); ++j) {
                size_t up = row[j];
                bool same = std::toupper((unsigned char)a[i - 1]) == std::toupper((unsigned char)b[j - 1]);
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
                diag = up;
            }
        }
        return row[b.size()];
    };
    std::vector<std::pair<size_t, size_t>> ranked; // distance, index
    for (size_t i = 0; i < codes.size(); ++i) ranked.push_back({distance(codes[i], icao), i});
    std::stable_sort(ranked.begin(), ranked.end(), [](auto x, auto y) { return x.first < y.first; });
    std::vector<std::string> out;
    for (size_t i = 0; i < ranked.size() && out.size() < count; ++i) out.push_back(codes[ranked[i].second]);
    return out;
}

std::string describeSkipped(const std::map<int, int>& skipped) {
    std::string s;
    for (auto [code, n] : skipped) s += (s.empty() ? "" : ", ") + std::to_string(code) + " x" + std::to_string(n);
    return s;
}

} // namespace tarmac
