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
// highlight matches the Phong model's with R·V. The four-argument form takes the shininess (before the ×3)
// and a factor on the specular term from the caller (step 10.4's Toksvig correction); the two-argument one is
// the lecture's, with the material's shininess.
vec4 adsColor(float cosTheta, float cosPhi, float shininess, float specularScale)
{
    vec3 ambient = ((globalAmbient * material.ambient) + (light.ambient * material.ambient)).xyz;
    vec3 diffuse = light.diffuse.xyz * material.diffuse.xyz * max(cosTheta, 0.0);
    vec3 specular = light.specular.xyz * material.specular.xyz * pow(max(cosPhi, 0.0), shininess * 3.0);
    return vec4(ambient + diffuse + specularScale * specular, 1.0);
}

vec4 adsColor(float cosTheta, float cosPhi)
{
    return adsColor(cosTheta, cosPhi, material.shininess, 1.0);
}
