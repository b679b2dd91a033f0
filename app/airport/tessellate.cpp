#include "airport/tessellate.h"

#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <deque>
#include <unordered_map>

namespace tarmac {

namespace {

struct TessState {
    std::deque<std::array<GLdouble, 3>> vertices; // stable addresses for GLU
    Triangulation out;
    std::unordered_map<const void*, uint32_t> index; // vertex -> position, shared by triangles
    bool failed = false;
};

// GLU asks for callbacks with the C calling convention through a generic pointer type.
using Callback = void (*)();

void onVertex(void* vertex, void* state) {
    auto* s = static_cast<TessState*>(state);
    auto* v = static_cast<std::array<GLdouble, 3>*>(vertex);
    auto [it, added] = s->index.try_emplace(vertex, uint32_t(s->out.positions.size()));
    if (added) s->out.positions.push_back({(*v)[0], (*v)[1]});
    s->out.indices.push_back(it->second);
}
void onCombine(GLdouble coords[3], void*[4], GLfloat[4], void** result, void* state) {
    auto* s = static_cast<TessState*>(state);
    s->vertices.push_back({coords[0], coords[1], coords[2]});
    *result = &s->vertices.back();
}
void onError(GLenum, void* state) { static_cast<TessState*>(state)->failed = true; }
// An edge-flag callback makes GLU emit separate triangles (no strips or fans).
void onEdgeFlag(GLboolean, void*) {}
void onBegin(GLenum, void*) {}
void onEnd(void*) {}

} // namespace

Triangulation tessellateRings(const std::vector<std::vector<glm::dvec2>>& rings) {
    TessState state;
    GLUtesselator* tess = gluNewTess();
    if (!tess) return {};
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, reinterpret_cast<Callback>(onBegin));
    gluTessCallback(tess, GLU_TESS_END_DATA, reinterpret_cast<Callback>(onEnd));
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<Callback>(onVertex));
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<Callback>(onCombine));
    gluTessCallback(tess, GLU_TESS_ERROR_DATA, reinterpret_cast<Callback>(onError));
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<Callback>(onEdgeFlag));
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessNormal(tess, 0, 0, 1);
    gluTessBeginPolygon(tess, &state);
    for (size_t r = 0; r < rings.size(); ++r) {
        std::vector<glm::dvec2> ring = rings[r];
        double area2 = 0; // twice the signed area: positive anticlockwise
        for (size_t i = 0; i < ring.size(); ++i) {
            glm::dvec2 a = ring[i], b = ring[(i + 1) % ring.size()];
            area2 += a.x * b.y - a.y * b.x;
        }
        if ((r == 0) != (area2 > 0)) std::reverse(ring.begin(), ring.end());
        gluTessBeginContour(tess);
        for (glm::dvec2 p : ring) {
            state.vertices.push_back({p.x, p.y, 0});
            gluTessVertex(tess, state.vertices.back().data(), &state.vertices.back());
        }
        gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
    gluDeleteTess(tess);
    if (state.failed || state.out.indices.size() % 3 != 0) return {};
    return std::move(state.out);
}

} // namespace tarmac
