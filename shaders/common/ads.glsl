// The lecture's ADS lighting (Blinn-Phong), in camera space: a positional light and a material.
struct PositionalLight {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec3 position;   // camera space
};
struct Material {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
};
uniform vec4 globalAmbient;
uniform PositionalLight light;
uniform Material material;

// cosTheta = dot(L, N), cosPhi = dot(H, N). The textbook triples the shininess for Blinn-Phong, so the
// highlight matches the Phong model's with R·V.
vec4 adsColor(float cosTheta, float cosPhi)
{
    vec3 ambient = ((globalAmbient * material.ambient) + (light.ambient * material.ambient)).xyz;
    vec3 diffuse = light.diffuse.xyz * material.diffuse.xyz * max(cosTheta, 0.0);
    vec3 specular = light.specular.xyz * material.specular.xyz * pow(max(cosPhi, 0.0), material.shininess * 3.0);
    return vec4(ambient + diffuse + specular, 1.0);
}
