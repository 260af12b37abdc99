// 2D overlays (HUD, notifications, loading and end screens): a unit quad placed by uRect in
// normalised device coordinates, its texture window chosen by uUvRect (animation frames).
layout(location = 0) in vec3 aPosition; // the unit quad: x, y in 0..1

uniform vec4 uRect;   // x0, y0, x1, y1 in NDC
uniform vec4 uUvRect; // u0, v0, u1, v1

out vec2 vUv;

void main() {
    vec2 q = aPosition.xy;
    vUv = mix(uUvRect.xy, uUvRect.zw, q);
    gl_Position = vec4(mix(uRect.xy, uRect.zw, q), 0.0, 1.0);
}
