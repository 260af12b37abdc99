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
uniform vec4 uSoundShape[kMaxSoundSources];  // x: 1 / ring width, y: audible range, z: 1 / range, w: intensity
uniform sampler1D uSoundWaveform;
uniform vec3 uSoundColour;
uniform usampler2D uSoundGrid;   // per cell: first entry << 8 | entry count
uniform sampler2D uSoundEntries; // per entry two texels: the source's uSoundSource and uSoundShape values
uniform vec4 uSoundGridTransform; // xy: world x, z of the grid's corner; zw: cells per metre
uniform ivec2 uSoundGridSize;
const int kSoundEntriesWidth = 1024; // texels per row (even: an entry's two texels share a row)

float soundWave(vec3 p, vec4 s, vec4 k) {
    float d = distance(p, s.xyz);
    float u = (s.w - d) * k.x;
    float inside = step(0.0, u) * step(u, 1.0) * step(d, k.y);
    return inside * textureLod(uSoundWaveform, u, 0.0).r * (1.0 - d * k.z) * k.w;
}

float soundIntensity(vec3 p) {
    float sum = 0.0;
#ifdef KAGE_SOUND_WAVES_REFERENCE
    for (int i = 0; i < uSoundCount; ++i) sum += soundWave(p, uSoundSource[i], uSoundShape[i]);
#else
    // The source data is copied into each entry: one fetch per entry instead of an index
    // fetch plus gathers from the uniform arrays (per-lane gathers are what llvmpipe pays for).
    ivec2 cell = ivec2(floor((p.xz - uSoundGridTransform.xy) * uSoundGridTransform.zw));
    bool inGrid = all(greaterThanEqual(cell, ivec2(0))) && all(lessThan(cell, uSoundGridSize));
    uint cellList = texelFetch(uSoundGrid, clamp(cell, ivec2(0), uSoundGridSize - 1), 0).r;
    int first = int(cellList >> 8u);
    int count = inGrid ? int(cellList & 255u) : 0;
    for (int e = first; e < first + count; ++e) {
        ivec2 at = ivec2((2 * e) % kSoundEntriesWidth, (2 * e) / kSoundEntriesWidth);
        sum += soundWave(p, texelFetch(uSoundEntries, at, 0), texelFetch(uSoundEntries, at + ivec2(1, 0), 0));
    }
#endif
    return sum;
}

vec3 soundLight(vec3 p, vec3 albedo) { return uSoundColour * albedo * soundIntensity(p); }
#else
vec3 soundLight(vec3 p, vec3 albedo) { return vec3(0.0); }
#endif
