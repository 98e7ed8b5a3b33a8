// SPDX-License-Identifier: Apache-2.0
#include "render/shaders.h"

namespace ts::render::shaders {

const char* const kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat3 uNormalMat;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
out vec3 vWorld;
out vec3 vNormal;
out vec4 vLight;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMat * aNormal;
    vLight = uLightViewProj * world;
    gl_Position = uViewProj * world;
}
)";

// Lighting in linear space: hemisphere ambient (sky above, floor bounce below), one
// directional light with a PCF-filtered shadow map, a faint Blinn-Phong highlight. The
// floor uses the same program with a procedural grid as its base colour.
const char* const kLitFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec4 vLight;
uniform vec4 uColor;
uniform vec3 uTowardsLight;
uniform vec3 uEye;
uniform float uAmbient;
uniform float uDiffuse;
uniform int uShadows;
uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;
uniform vec4 uTint;
uniform int uGrid;
uniform float uGridSpacing;
uniform float uGridFade;
uniform vec3 uGridLine;
uniform vec3 uFogColor;
out vec4 fragColor;

float shadowFactor(vec3 n) {
    if (uShadows == 0) return 1.0;
    vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
    if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
    float slope = 1.0 - max(dot(n, uTowardsLight), 0.0);
    p.z -= 0.0015 + 0.004 * slope;
    // Four bilinear-filtered comparisons (each already a 2x2 PCF): a soft 4x4-texel edge.
    vec2 d = vec2(uShadowTexel);
    float sum = texture(uShadowMap, vec3(p.xy + vec2(-d.x, -d.y), p.z));
    sum += texture(uShadowMap, vec3(p.xy + vec2(d.x, -d.y), p.z));
    sum += texture(uShadowMap, vec3(p.xy + vec2(-d.x, d.y), p.z));
    sum += texture(uShadowMap, vec3(p.xy + vec2(d.x, d.y), p.z));
    return sum * 0.25;
}

float gridLines(vec2 coord, float width) {
    vec2 d = abs(fract(coord - 0.5) - 0.5) / max(fwidth(coord), vec2(1e-6));
    return 1.0 - min(min(d.x, d.y) / width, 1.0);
}

void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 base = uColor.rgb;
    if (uGrid != 0) {
        vec2 coord = vWorld.xy / uGridSpacing;
        float minor = gridLines(coord, 1.0);
        float major = gridLines(coord / 4.0, 1.6);
        float fade = 1.0 - smoothstep(0.55 * uGridFade, uGridFade, length(vWorld.xy));
        float line = max(minor * 0.45, major * 0.8) * fade;
        vec3 lineColor = uGridLine;
        vec2 axis = abs(vWorld.xy) / max(fwidth(vWorld.xy), vec2(1e-6));
        if (axis.y < 1.5) lineColor = vec3(0.62, 0.16, 0.13);
        if (axis.x < 1.5) lineColor = vec3(0.16, 0.45, 0.16);
        if (min(axis.x, axis.y) < 1.5) line = max(line, 0.8 * fade);
        base = mix(base, lineColor, line);
    }
    vec3 L = normalize(uTowardsLight);
    float ndl = max(dot(n, L), 0.0);
    float shadow = ndl > 0.0 ? shadowFactor(n) : 1.0;
    float hemi = 0.5 + 0.5 * n.z;
    vec3 ambient = uAmbient * mix(vec3(0.55, 0.52, 0.5), vec3(1.0, 1.02, 1.08), hemi);
    vec3 V = normalize(uEye - vWorld);
    vec3 H = normalize(L + V);
    float spec = uGrid != 0 ? 0.0 : pow(max(dot(n, H), 0.0), 40.0) * 0.18 * ndl * shadow;
    // Light from the viewer's side keeps faces turned from the sun readable.
    float rim = 0.12 * max(dot(n, V), 0.0);
    vec3 c = base * (ambient + uDiffuse * ndl * shadow + rim) + vec3(spec);
    c = mix(c, uTint.rgb, uTint.a);
    if (uGrid != 0) {
        // The floor fades into the horizon instead of ending at an edge.
        float fog = smoothstep(uGridFade, 4.0 * uGridFade, length(vWorld.xy));
        c = mix(c, uFogColor, fog);
    }
    fragColor = vec4(pow(max(c, vec3(0.0)), vec3(1.0 / 2.2)), uColor.a);
}
)";

const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj * uModel * vec4(aPos, 1.0); }
)";

const char* const kDepthFragment = R"(#version 330 core
void main() {}
)";

const char* const kIdFragment = R"(#version 330 core
uniform uint uId;
layout(location = 0) out uint fragId;
void main() { fragId = uId; }
)";

const char* const kFlatFragment = R"(#version 330 core
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

const char* const kFullscreenVertex = R"(#version 330 core
out vec2 vUv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;
void main() { fragColor = vec4(mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y)), 1.0); }
)";

// Outline of the selection mask: a pixel outside the mask within uRadius pixels of it.
// The mask's red channel is 1 for selected items, its green channel 1 for hovered ones.
const char* const kOutlineFragment = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uMask;
uniform vec2 uTexel;
uniform float uRadius;
uniform vec4 uSelect;
uniform vec4 uHover;
out vec4 fragColor;
void main() {
    vec2 here = texture(uMask, vUv).rg;
    float sel = 0.0;
    float hov = 0.0;
    int r = int(ceil(uRadius));
    for (int i = -r; i <= r; ++i)
        for (int j = -r; j <= r; ++j) {
            float d = length(vec2(i, j));
            if (d > uRadius + 0.5) continue;
            float w = clamp(uRadius + 0.5 - d, 0.0, 1.0);
            vec2 m = texture(uMask, vUv + vec2(i, j) * uTexel).rg;
            sel = max(sel, m.r * w);
            hov = max(hov, m.g * w);
        }
    sel *= 1.0 - here.r;
    hov *= 1.0 - max(here.g, here.r);
    if (sel > 0.0) fragColor = vec4(uSelect.rgb, sel * uSelect.a);
    else if (hov > 0.0) fragColor = vec4(uHover.rgb, hov * uHover.a);
    else discard;
}
)";

// A segment as a quad of constant pixel width: each vertex knows the other end of its
// segment and which side it lies on.
const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aOther;
layout(location = 2) in float aSide;
uniform mat4 uViewProj;
uniform vec2 uViewport;
uniform float uWidth;
uniform float uDepthBias;
void main() {
    vec4 a = uViewProj * vec4(aPos, 1.0);
    vec4 b = uViewProj * vec4(aOther, 1.0);
    float wa = max(a.w, 1e-4);
    float wb = max(b.w, 1e-4);
    vec2 sa = a.xy / wa * uViewport * 0.5;
    vec2 sb = b.xy / wb * uViewport * 0.5;
    vec2 dir = sb - sa;
    dir = length(dir) > 1e-5 ? normalize(dir) : vec2(1.0, 0.0);
    vec2 offset = vec2(-dir.y, dir.x) * aSide * uWidth * 0.5;
    a.xy += offset / (uViewport * 0.5) * wa;
    a.z -= uDepthBias * wa;
    gl_Position = a;
}
)";

const char* const kLineFragment = R"(#version 330 core
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

const char* const kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uViewProj;
uniform float uSize;
uniform float uDepthBias;
void main() {
    gl_Position = uViewProj * vec4(aPos, 1.0);
    gl_Position.z -= uDepthBias * gl_Position.w;
    gl_PointSize = uSize;
}
)";

const char* const kPointFragment = R"(#version 330 core
uniform vec4 uColor;
uniform float uSize;
out vec4 fragColor;
void main() {
    float d = length(gl_PointCoord - vec2(0.5)) * uSize;
    float a = clamp(uSize * 0.5 - d + 0.5, 0.0, 1.0);
    if (a <= 0.0) discard;
    fragColor = vec4(uColor.rgb, uColor.a * a);
}
)";

const char* const kTextVertex = R"(#version 330 core
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColor;
uniform vec2 uViewport;
out vec2 vUv;
out vec4 vColor;
void main() {
    vUv = aUv;
    vColor = aColor;
    gl_Position = vec4(aPixel / uViewport * 2.0 - 1.0, 0.0, 1.0);
    gl_Position.y = -gl_Position.y;
}
)";

const char* const kTextFragment = R"(#version 330 core
in vec2 vUv;
in vec4 vColor;
uniform sampler2D uFont;
out vec4 fragColor;
void main() {
    float a = texture(uFont, vUv).r;
    if (a <= 0.0) discard;
    fragColor = vec4(vColor.rgb, vColor.a * a);
}
)";

} // namespace ts::render::shaders
