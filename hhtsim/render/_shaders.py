"""GLSL for pyrender's forward pass: Lambert + Blinn shading instead of its full PBR shader.

pyrender's ``mesh.frag`` evaluates a physically based model with image-based-lighting hooks for
every pixel; in software GL (llvmpipe) that fragment work was most of a frame. These shaders take
the same inputs (pyrender's vertex layout defines, ``material.*``, ``directional_lights[]``,
``ambient_light``, ``cam_pos``) so pyrender drives them unchanged, and they do much less:

- the vertex shader uses the model matrix itself for normals (our poses are rigid, so the
  inverse transpose pyrender computes per vertex equals the matrix), which also keeps the
  singular shadow-projection matrix harmless;
- the fragment shader is Lambert diffuse plus a Blinn highlight from the directional lights.
  ``material.metallic_factor`` carries the shading mode instead of metalness (hhtsim renders no
  metal; pyrender keeps it in [0, 1]): 0 lit, 0.5 unlit (markers), 1 the floor's checkerboard, computed from the world position
  and box-filtered so distant tiles do not shimmer, times the base colour. Shadows are drawn in
  the checkerboard mode with a darker base colour, opaque: overlapping shadows of several geoms then have the
  same colour (no double darkening, no depth fighting to see).
"""

from __future__ import annotations

from .scene import FLOOR_TILES, TILE_M

__all__ = ["CHECKER", "LIT", "SOURCES", "UNLIT"]

#: Shading modes (``material.metallic_factor``).
LIT, UNLIT, CHECKER = 0.0, 0.5, 1.0

MESH_VERT = """#version 330 core
layout(location = 0) in vec3 position;
#ifdef NORMAL_LOC
layout(location = NORMAL_LOC) in vec3 normal;
#endif
#ifdef COLOR_0_LOC
layout(location = COLOR_0_LOC) in vec4 color_0;
#endif
layout(location = INST_M_LOC) in mat4 inst_m;

uniform mat4 M;
uniform mat4 V;
uniform mat4 P;

out vec3 frag_position;
#ifdef NORMAL_LOC
out vec3 frag_normal;
#endif
#ifdef COLOR_0_LOC
out vec4 color_multiplier;
#endif

void main()
{
    mat4 MI = M * inst_m;
    vec4 world = MI * vec4(position, 1.0);
    gl_Position = P * V * world;
    frag_position = world.xyz;
#ifdef NORMAL_LOC
    frag_normal = mat3(MI) * normal;
#endif
#ifdef COLOR_0_LOC
    color_multiplier = color_0;
#endif
}
"""

MESH_FRAG = """#version 330 core
struct DirectionalLight {
    vec3 color;
    float intensity;
    vec3 direction;
};
struct Material {
    vec3 emissive_factor;
#ifdef USE_METALLIC_MATERIAL
    vec4 base_color_factor;
    float metallic_factor;
    float roughness_factor;
#endif
};

uniform Material material;
uniform DirectionalLight directional_lights[MAX_DIRECTIONAL_LIGHTS];
uniform int n_directional_lights;
uniform vec3 cam_pos;
uniform vec3 ambient_light;

in vec3 frag_position;
#ifdef NORMAL_LOC
in vec3 frag_normal;
#endif
#ifdef COLOR_0_LOC
in vec4 color_multiplier;
#endif

out vec4 frag_color;

void main()
{
#ifdef USE_METALLIC_MATERIAL
    vec4 base = material.base_color_factor;
    bool unlit = material.metallic_factor >= 0.25;
#else
    vec4 base = vec4(1.0);
    bool unlit = false;
#endif
#ifdef COLOR_0_LOC
    base *= color_multiplier;
#endif
    vec3 c = base.rgb;
#ifdef USE_METALLIC_MATERIAL
    if (material.metallic_factor >= 0.75) {
        // box-filtered checkerboard (tiles TILE_M wide, aligned to the world axes)
        vec2 p = frag_position.xy / TILE_M;
        vec2 w = fwidth(p) + 1e-4;
        vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5)
                        - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
        float f = 0.5 - 0.5 * i.x * i.y;
        c *= mix(TILE_A, TILE_B, f);
    }
#endif
#ifdef NORMAL_LOC
    if (!unlit) {
        vec3 n = normalize(frag_normal);
        vec3 v = normalize(cam_pos - frag_position);
        if (dot(n, v) < 0.0) n = -n;
        c = ambient_light * base.rgb + material.emissive_factor;
        for (int i = 0; i < n_directional_lights; i++) {
            vec3 l = -directional_lights[i].direction;
            vec3 li = directional_lights[i].color * directional_lights[i].intensity;
            float nl = max(dot(n, l), 0.0);
            float spec = nl > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), 24.0) : 0.0;
            c += li * (base.rgb * nl + 0.12 * spec);
        }
    }
#endif
    frag_color = vec4(clamp(c, 0.0, 1.0), base.a);
}
"""


def _vec3(rgba) -> str:
    return "vec3({:.4f}, {:.4f}, {:.4f})".format(*rgba[:3])


MESH_FRAG = (MESH_FRAG.replace("TILE_M", f"{TILE_M:.6f}")
             .replace("TILE_A", _vec3(FLOOR_TILES[0])).replace("TILE_B", _vec3(FLOOR_TILES[1])))

#: file name -> source, as pyrender's shader cache asks for them.
SOURCES = {"mesh.vert": MESH_VERT, "mesh.frag": MESH_FRAG}
