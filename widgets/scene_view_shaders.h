#pragma once

// The 3-D view's GLSL 3.3 core programs: lit meshes, and path traces drawn as screen-space
// quads by a geometry shader (core profiles draw 1-pixel lines only).

namespace sinergia::widgets::shaders {

constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 viewProjection;
uniform mat4 model;
out vec3 worldNormal;
void main() {
    worldNormal = mat3(model) * normal;
    gl_Position = viewProjection * model * vec4(position, 1.0);
})";

constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 worldNormal;
uniform vec4 color;
out vec4 fragment;
void main() {
    vec3 n = normalize(worldNormal);
    float key = max(dot(n, normalize(vec3(0.4, -0.6, 0.8))), 0.0);
    float fill = max(dot(n, normalize(vec3(-0.5, 0.7, 0.3))), 0.0);
    vec3 lit = color.rgb * (0.30 + 0.65 * key + 0.25 * fill);
    fragment = vec4(min(lit, vec3(1.0)), color.a);
})";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
out vec3 vertexColor;
void main() {
    vertexColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
})";

// core profiles draw lines one pixel wide: each segment becomes a screen-space quad of `width` pixels
constexpr const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform float width;
in vec3 vertexColor[];
out vec3 lineColor;
void main() {
    vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
    if (a.w <= 0.0 || b.w <= 0.0) return;  // behind the camera
    vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
    vec2 d = sb - sa;
    if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
    vec2 n = normalize(vec2(-d.y, d.x)) * width / viewport;
    lineColor = vertexColor[0]; gl_Position = vec4((a.xy / a.w + n) * a.w, a.zw); EmitVertex();
    lineColor = vertexColor[0]; gl_Position = vec4((a.xy / a.w - n) * a.w, a.zw); EmitVertex();
    lineColor = vertexColor[1]; gl_Position = vec4((b.xy / b.w + n) * b.w, b.zw); EmitVertex();
    lineColor = vertexColor[1]; gl_Position = vec4((b.xy / b.w - n) * b.w, b.zw); EmitVertex();
    EndPrimitive();
})";

constexpr const char* kLineFragment = R"(#version 330 core
in vec3 lineColor;
out vec4 fragment;
void main() { fragment = vec4(lineColor, 1.0); })";

}  // namespace sinergia::widgets::shaders
