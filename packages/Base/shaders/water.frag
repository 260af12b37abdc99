// Water (thesis 6.3.2): per fragment, the eye ray is reflected and refracted about the
// surface normal from two scrolling normal maps. The reflection looks up the sky cube map;
// the refraction travels to the bed `depth` metres below and looks up the bed texture there.
// The two are blended by the Fresnel term (Schlick), so water mirrors the sky at grazing
// angles and shows its bed when seen from above.
#include "Base/shaders/lighting.glsl"

in vec3 vWorld;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;
in vec4 vColour;

uniform samplerCube uSky;
uniform sampler2D uNormal;
uniform sampler2D uBed;
uniform vec2 uNormalScroll;
uniform vec3 uCameraPosition;
uniform vec4 uTint;
uniform float uTime;
uniform float uDepth;
uniform float uBedScale;
uniform float uRippleScale;

layout(location = 0) out vec4 fragColour;
layout(location = 1) out vec4 fragGlow;

void main() {
    vec2 uv = vUv * uRippleScale;
    vec3 a = texture(uNormal, uv + uNormalScroll * uTime).xyz * 2.0 - 1.0;
    vec3 b = texture(uNormal, uv * 1.7 - uNormalScroll.yx * (0.8 * uTime)).xyz * 2.0 - 1.0;
    // The surface lies in the x-z plane: the maps' x, y tilt the up normal along x and z.
    vec3 n = normalize(vec3(a.x + b.x, 2.0, a.y + b.y));
    vec3 incident = normalize(vWorld - uCameraPosition);
    vec3 reflection = texture(uSky, reflect(incident, n)).rgb;
    vec3 t = refract(incident, n, 1.0 / 1.33);
    vec3 bedPoint = vWorld + t * (max(uDepth, 0.0) / max(-t.y, 0.05));
    vec3 bedAlbedo = texture(uBed, bedPoint.xz * uBedScale).rgb * uTint.rgb;
    vec3 refraction = shadeLights(bedPoint, vec3(0.0, 1.0, 0.0), -incident, bedAlbedo, vec3(0.0), 1.0);
    float cosine = max(dot(-incident, n), 0.0);
    float fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);
    fragColour = vec4(mix(refraction, reflection, fresnel), 1.0);
    fragGlow = vec4(0.0, 0.0, 0.0, 1.0);
}
