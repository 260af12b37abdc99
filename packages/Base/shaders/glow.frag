// The glow post-process (the red lanterns): the `map` glow buffer is blurred in two
// separable passes (GLOW_BLUR with uDirection along x, then y) and added to the scene
// (GLOW_COMPOSITE).
in vec2 vUv;

uniform sampler2D uSource; // blur: the buffer to blur; composite: the scene colour
uniform sampler2D uGlow;   // composite: the blurred glow
uniform vec2 uDirection;   // blur: one texel step along the blur axis
uniform float uGlowIntensity;

layout(location = 0) out vec4 fragColour;

void main() {
#ifdef GLOW_BLUR
    // 9-tap Gaussian (sigma ~ 2 texels), weights sum to 1.
    const float w[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);
    vec3 sum = texture(uSource, vUv).rgb * w[0];
    for (int i = 1; i < 5; ++i) {
        sum += texture(uSource, vUv + uDirection * (float(i) * 1.5)).rgb * w[i];
        sum += texture(uSource, vUv - uDirection * (float(i) * 1.5)).rgb * w[i];
    }
    fragColour = vec4(sum, 1.0);
#else
    vec4 scene = texture(uSource, vUv);
    fragColour = vec4(scene.rgb + texture(uGlow, vUv).rgb * uGlowIntensity, 1.0);
#endif
}
