// A quad over the whole target, for post-processing passes.
layout(location = 0) in vec3 aPosition; // the unit quad: x, y in 0..1

out vec2 vUv;

void main() {
    vUv = aPosition.xy;
    gl_Position = vec4(aPosition.xy * 2.0 - 1.0, 0.0, 1.0);
}
