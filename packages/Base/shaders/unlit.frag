// Unlit 2D and overlay surfaces (thesis 6.3.5): opaque by default, ALPHA_TEST for 1-bit
// transparency (discard below the cutoff), ALPHA_BLEND for 8-bit transparency (blended by
// the material's states).
in vec2 vUv;

uniform sampler2D uDiffuse;
uniform vec4 uTint;
uniform vec4 uColour;
uniform float uAlphaCutoff;

layout(location = 0) out vec4 fragColour;

void main() {
    vec4 c = texture(uDiffuse, vUv) * uTint * uColour;
#if defined(ALPHA_TEST)
    if (c.a < uAlphaCutoff) discard;
    c.a = 1.0;
#elif !defined(ALPHA_BLEND)
    c.a = 1.0;
#endif
    fragColour = c;
}
