in vec3 vDirection;

uniform samplerCube uSky;
uniform vec4 uTint;

layout(location = 0) out vec4 fragColour;

void main() {
    fragColour = vec4(texture(uSky, normalize(vDirection)).rgb * uTint.rgb, 1.0);
}
