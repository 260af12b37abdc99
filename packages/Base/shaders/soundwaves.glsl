// The per-fragment sound wavefront (thesis 6.3.3.1): a surface point at distance d from a
// source that started t seconds ago receives I = f(t - d/c), f being the waveform (a 1D
// texture spanning its duration), fading linearly to zero at the audible range. Sources are
// summed. Written as u = (front - d) / width with front = c t and width = c * duration, so
// u in [0, 1] is the ring between the wavefront and its tail.
//
// KAGE_SOUND_WAVES: the renderer bins sources on the CPU into a world-space grid (x, z
// cells); a fragment reads its cell's list and pays only for rings that can reach the cell.
// KAGE_SOUND_WAVES_REFERENCE: the plain loop over every source (the test reference).
#if defined(KAGE_SOUND_WAVES) || defined(KAGE_SOUND_WAVES_REFERENCE)
const int kMaxSoundSources = 128;
uniform int uSoundCount;
uniform vec4 uSoundSource[kMaxSoundSources]; // xyz position, w: front radius c * t
uniform vec4 uSoundShape[kMaxSoundSources];  // x: 1 / ring width, y: 1 / audible range, z: waveform layer, w: intensity
uniform sampler1DArray uSoundWaveforms; // one waveform per layer
uniform vec3 uSoundColour;
uniform sampler2D uSoundGrid;    // per cell: u, v of its first entry, entry count (0 outside the grid)
uniform sampler2D uSoundEntries; // per entry two texels side by side: the source's uSoundSource and uSoundShape values
uniform vec4 uSoundGridTransform; // xy: world x, z of the grid's corner; zw: grid texture coordinates per metre
uniform float uSoundEntryStep;    // 1 / the entries texture's width

// One test for "inside the ring and within range": u (1 - u) >= 0 exactly when u is in [0, 1],
// and the fade 1 - d / range >= 0 exactly when d <= range (no division: k.y is 1 / range).
float soundWave(vec3 p, vec4 s, vec4 k) {
    float d = distance(p, s.xyz);
    float u = (s.w - d) * k.x;
    float fade = 1.0 - d * k.y;
    float inside = step(0.0, min(u - u * u, fade));
    return inside * textureLod(uSoundWaveforms, vec2(u, k.z), 0.0).r * fade * k.w;
}

float soundIntensity(vec3 p) {
    float sum = 0.0;
#ifdef KAGE_SOUND_WAVES_REFERENCE
    for (int i = 0; i < uSoundCount; ++i) sum += soundWave(p, uSoundSource[i], uSoundShape[i]);
#else
    // The source data is copied into each entry (no gathers from the uniform arrays), and
    // every address is float maths on texel centres: llvmpipe pays more for integer textures
    // and integer address arithmetic than for the fetches.
    vec4 cell = textureLod(uSoundGrid, (p.xz - uSoundGridTransform.xy) * uSoundGridTransform.zw, 0.0);
    vec2 at = cell.xy;
    for (float k = 0.0; k < cell.z; k += 1.0) {
        sum += soundWave(p, textureLod(uSoundEntries, at, 0.0), textureLod(uSoundEntries, at + vec2(uSoundEntryStep, 0.0), 0.0));
        at.x += 2.0 * uSoundEntryStep;
    }
#endif
    return sum;
}

vec3 soundLight(vec3 p, vec3 albedo) { return uSoundColour * albedo * soundIntensity(p); }
#else
vec3 soundLight(vec3 p, vec3 albedo) { return vec3(0.0); }
#endif
