/* The smallest complete GLSL 1.10 fragment shader around the thesis's Phong equation (§2.3),
 *     I = Ia*ka + Id*kd*(L.N) + Is*ks*(R.V)^n,
 * combined with the §2.4 cube-map fragment shader: the lit base colour and the environment are
 * averaged as in §2.4, and the highlight is added on top. Lighting reads gl_LightSource[0] and
 * gl_FrontMaterial in eye space. */
uniform sampler2D baseMap;
uniform samplerCube cubeMap;

varying vec3 eyePosition;
varying vec3 eyeNormal;

void main( void )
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

    vec4 base_color = texture2D( baseMap, gl_TexCoord[0].xy );
    vec3 cube_color = textureCube(cubeMap, gl_TexCoord[1].xyz).rgb;

    gl_FragColor = vec4((base_color.rgb * ambientDiffuse + cube_color) / 2.0 + specular, 1.0);
}
