#include "scene/gltf_extras.h"

#include <cmath>

namespace tarmac {

using V = tinygltf::Value;

namespace {

V numbers(std::initializer_list<double> xs) {
    V::Array a;
    for (double x : xs) a.push_back(V(x));
    return V(a);
}

// The first value for `key` along the chain.
const V* lookup(const std::vector<const V*>& chain, const char* key) {
    for (const V* v : chain)
        if (v->IsObject() && v->Has(key)) return &v->Get(key);
    return nullptr;
}

glm::vec3 readColor(const V& e, const char* key, glm::vec3 fallback, const std::string& path) {
    if (!e.Has(key)) return fallback;
    const V& c = e.Get(key);
    if (!c.IsArray() || c.ArrayLen() != 3) throw InputError(path + ": scene extras." + key + " must be [r, g, b]");
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!c.Get(i).IsNumber()) throw InputError(path + ": scene extras." + key + " must be [r, g, b]");
        out[i] = float(c.Get(i).GetNumberAsDouble());
        if (!(out[i] >= 0 && out[i] <= 1)) throw InputError(path + ": scene extras." + key + " values must be 0 to 1");
    }
    return out;
}

std::vector<double> readNumbers(const V& v, const std::string& what, const std::string& path) {
    std::vector<double> out;
    if (!v.IsArray()) throw InputError(path + ": scene extras." + what + " must be an array of numbers");
    for (size_t i = 0; i < v.ArrayLen(); ++i) {
        const V& x = v.Get(int(i));
        if (!x.IsNumber() || !std::isfinite(x.GetNumberAsDouble()))
            throw InputError(path + ": scene extras." + what + " must be an array of finite numbers");
        out.push_back(x.GetNumberAsDouble());
    }
    return out;
}

} // namespace

V markingExtras(const Marking& m) {
    V::Object e;
    e["width"] = V(m.width);
    e["cap"] = V(std::string(capName(m.cap)));
    e["smooth"] = V(m.smooth);
    if (m.dashOn > 0) e["dash"] = numbers({m.dashOn, m.dashOff});
    if (m.lines > 1) {
        e["lines"] = V(m.lines);
        e["spacing"] = V(m.spacing);
    }
    if (m.rim.w > 0) e["rim"] = numbers({double(m.rim.x), double(m.rim.y), double(m.rim.z), double(m.rim.w)});
    return V(e);
}

V fillExtras(const Region& r, const Ring& ring) {
    V::Object e;
    e["fill"] = V(true);
    if (!ring.leaving.empty()) {
        V::Array t;
        for (size_t i = 0; i < ring.leaving.size(); ++i)
            for (double x : {ring.leaving[i].x, ring.leaving[i].y, ring.arriving[i].x, ring.arriving[i].y}) t.push_back(V(x));
        e["tangents"] = V(t);
    }
    e["smooth"] = V(ring.smooth);
    e["fillRule"] = V(std::string(r.rule == FillRule::NonZero ? "nonzero" : "evenodd"));
    return V(e);
}

V sceneExtras(const Scene& s) {
    auto color = [](glm::vec3 c) { return numbers({double(c.x), double(c.y), double(c.z)}); };
    V::Object e;
    e["sky"] = color(s.skyColor);
    e["ground"] = color(s.groundColor);
    if (s.hasExtent) e["extent"] = numbers({s.extentMin.x, s.extentMin.y, s.extentMax.x, s.extentMax.y});
    if (!s.runways.empty()) {
        V::Array runways;
        for (const Runway& r : s.runways) {
            V::Object o;
            o["name"] = V(r.name);
            o["ends"] = numbers({r.threshold1.x, r.threshold1.y, r.threshold2.x, r.threshold2.y});
            o["width"] = V(r.width);
            runways.push_back(V(o));
        }
        e["runways"] = V(runways);
    }
    if (!s.taxiRoute.empty()) {
        V::Array route;
        for (glm::dvec2 p : s.taxiRoute) route.push_back(V(p.x)), route.push_back(V(p.y));
        e["taxiRoute"] = V(route);
    }
    return V(e);
}

void applyMarkingExtras(Marking& m, const std::vector<const V*>& chain, const std::string& where) {
    auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
    if (const V* w = lookup(chain, "width")) {
        if (!w->IsNumber()) fail("extras.width must be a number of metres");
        m.width = w->GetNumberAsDouble();
        if (!(std::isfinite(m.width) && m.width > 0)) fail("extras.width must be positive and finite");
    }
    if (const V* c = lookup(chain, "cap")) {
        std::string cap = c->IsString() ? c->Get<std::string>() : std::string("(not a string)");
        if (cap == "round") m.cap = Cap::Round;
        else if (cap == "butt") m.cap = Cap::Butt;
        else fail("unknown cap '" + cap + "' (expected \"round\" or \"butt\")");
    }
    if (const V* s = lookup(chain, "smooth")) {
        if (!s->IsBool()) fail("extras.smooth must be true or false");
        m.smooth = s->Get<bool>();
    }
    if (const V* d = lookup(chain, "dash")) {
        if (!d->IsArray() || d->ArrayLen() != 2 || !d->Get(0).IsNumber() || !d->Get(1).IsNumber())
            fail("extras.dash must be [on, off] in metres");
        m.dashOn = d->Get(0).GetNumberAsDouble();
        m.dashOff = d->Get(1).GetNumberAsDouble();
        if (!(m.dashOn > 0 && m.dashOff >= 0 && std::isfinite(m.dashOn + m.dashOff)))
            fail("extras.dash needs on > 0 and off >= 0 (a zero period is refused)");
    }
    if (const V* l = lookup(chain, "lines")) {
        double n = l->IsNumber() ? l->GetNumberAsDouble() : -1;
        if (n != std::floor(n) || n < 1 || n > kMaxParallelLines)
            fail("extras.lines must be a whole number from 1 to " + std::to_string(kMaxParallelLines));
        m.lines = int(n);
    }
    if (const V* sp = lookup(chain, "spacing")) {
        if (!sp->IsNumber()) fail("extras.spacing must be a number of metres");
        m.spacing = sp->GetNumberAsDouble();
    }
    if (m.lines > 1 && !(std::isfinite(m.spacing) && m.spacing >= m.width))
        fail("extras.spacing must be at least the width when lines > 1");
    if (const V* r = lookup(chain, "rim")) {
        bool ok = r->IsArray() && r->ArrayLen() == 4;
        for (int k = 0; ok && k < 4; ++k) {
            double x = r->Get(k).IsNumber() ? r->Get(k).GetNumberAsDouble() : -1;
            ok = x >= 0 && x <= 1;
            if (ok) m.rim[k] = float(x);
        }
        if (!ok) fail("extras.rim must be [r, g, b, a], linear, each 0 to 1 (the colour of the border the line lies on)");
    }
}

std::vector<double> fillTangents(const V& primitiveExtras, size_t points, const std::string& where) {
    if (!primitiveExtras.IsObject() || !primitiveExtras.Has("tangents")) return {};
    std::vector<double> t = readNumbers(primitiveExtras.Get("tangents"), "tangents", where);
    if (t.size() != 4 * points)
        throw InputError(where + ": extras.tangents needs 4 numbers per point (leaving x, y, arriving x, y), " +
                         std::to_string(4 * points) + " here, not " + std::to_string(t.size()));
    return t;
}

bool terrainExtra(const std::vector<const V*>& chain, const std::string& where) {
    const V* t = lookup(chain, "terrain");
    if (!t) return false;
    if (!t->IsBool()) throw InputError(where + ": extras.terrain must be true or false");
    return t->Get<bool>();
}

bool applyFillExtras(Region& r, const std::vector<const V*>& chain, const std::string& where) {
    auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
    const V* f = lookup(chain, "fill");
    if (!f) return false;
    if (!f->IsBool()) fail("extras.fill must be true or false");
    if (const V* rule = lookup(chain, "fillRule")) {
        std::string name = rule->IsString() ? rule->Get<std::string>() : std::string("(not a string)");
        if (name == "evenodd") r.rule = FillRule::EvenOdd;
        else if (name == "nonzero") r.rule = FillRule::NonZero;
        else fail("unknown fillRule '" + name + "' (expected \"evenodd\" or \"nonzero\")");
    }
    return f->Get<bool>();
}

void applySceneExtras(const V& e, Scene& scene, const std::string& path) {
    if (!e.IsObject()) return;
    scene.skyColor = readColor(e, "sky", scene.skyColor, path);
    scene.groundColor = readColor(e, "ground", scene.groundColor, path);
    if (e.Has("extent")) {
        std::vector<double> x = readNumbers(e.Get("extent"), "extent", path);
        if (x.size() != 4 || !(x[0] < x[2] && x[1] < x[3]))
            throw InputError(path + ": scene extras.extent must be [xmin, ymin, xmax, ymax]");
        scene.hasExtent = true;
        scene.extentMin = {x[0], x[1]};
        scene.extentMax = {x[2], x[3]};
    }
    if (e.Has("runways")) {
        const V& r = e.Get("runways");
        if (!r.IsArray()) throw InputError(path + ": scene extras.runways must be an array");
        for (size_t i = 0; i < r.ArrayLen(); ++i) {
            const V& rw = r.Get(int(i));
            if (!rw.IsObject() || !rw.Has("ends"))
                throw InputError(path + ": scene extras.runways[" + std::to_string(i) + "] needs ends");
            std::vector<double> ends = readNumbers(rw.Get("ends"), "runways.ends", path);
            if (ends.size() != 4) throw InputError(path + ": scene extras.runways ends must be [x1, y1, x2, y2]");
            Runway run;
            run.threshold1 = {ends[0], ends[1]};
            run.threshold2 = {ends[2], ends[3]};
            if (rw.Has("name") && rw.Get("name").IsString()) run.name = rw.Get("name").Get<std::string>();
            if (rw.Has("width") && rw.Get("width").IsNumber()) run.width = rw.Get("width").GetNumberAsDouble();
            scene.runways.push_back(run);
        }
    }
    if (e.Has("taxiRoute")) {
        std::vector<double> pts = readNumbers(e.Get("taxiRoute"), "taxiRoute", path);
        if (pts.size() % 2) throw InputError(path + ": scene extras.taxiRoute must be [x, y, x, y, ...]");
        for (size_t i = 0; i + 1 < pts.size(); i += 2) scene.taxiRoute.push_back({pts[i], pts[i + 1]});
    }
}

} // namespace tarmac
