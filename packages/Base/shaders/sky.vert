// The skydome: one triangle covering the screen at the far plane; each pixel looks up the
// sky cube map along its view direction, so the sky never moves with the camera's position.
layout(location = 0) in vec3 aPosition; // the unit quad: x, y in 0..1

uniform mat4 uInverseViewProjection;

out vec3 vDirection;

void main() {
    vec2 ndc = aPosition.xy * 2.0 - 1.0;
    vec4 far = uInverseViewProjection * vec4(ndc, 1.0, 1.0);
    vec4 near = uInverseViewProjection * vec4(ndc, -1.0, 1.0);
    vDirection = far.xyz / far.w - near.xyz / near.w;
    gl_Position = vec4(ndc, 1.0, 1.0);
}
