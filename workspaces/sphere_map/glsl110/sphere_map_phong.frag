/* The smallest complete GLSL 1.10 fragment shader around the thesis's Phong equation (§2.3),
 *     I = Ia*ka + Id*kd*(L.N) + Is*ks*(R.V)^n,
 * which the thesis gives only as a formula: the §2.3 sphere-map fragment shader with the
 * lighting added, reading gl_LightSource[0] and gl_FrontMaterial as a 2008 host set them.
 * The lit base colour gets the reflection added as in §2.3. */
uniform sampler2D colorMap;
uniform sampler2D envMap;

const float reflection = 0.4; // faktor odbijanja svjetlosti

varying vec3 eyePosition;
varying vec3 eyeNormal;

void main (void)
{
    vec3 N = normalize(eyeNormal);
    vec3 L = normalize(gl_LightSource[0].position.xyz - eyePosition);
    vec3 V = normalize(-eyePosition);
    vec3 R = reflect(-L, N);
    float LdotN = dot(L, N);

    vec3 ambientDiffuse = gl_LightSource[0].ambient.rgb * gl_FrontMaterial.ambient.rgb
                        + gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb * max(LdotN, 0.0);
    vec3 specular = vec3(0.0);
    if (LdotN > 0.0)
        specular = gl_LightSource[0].specular.rgb * gl_FrontMaterial.specular.rgb
                 * pow(max(dot(R, V), 0.0), gl_FrontMaterial.shininess);

    vec4 color = texture2D( colorMap, gl_TexCoord[0].st);
    vec4 env = texture2D( envMap, gl_TexCoord[1].st);

    gl_FragColor = vec4(color.rgb * ambientDiffuse + specular + env.rgb * reflection, 1.0);
}
