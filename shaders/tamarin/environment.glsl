// The procedural environment of host/scene/procedural_environment.cpp, ported line for line to
// GLSL so a pass can render the same surroundings the host bakes into sphere and cube maps.
// World Y is up; radiance is linear HDR. Keep the two in step: the reference renderer and the
// generated textures use the C++ version.

const vec3 tam_env_zenith_blue = vec3(0.08, 0.20, 0.60);
const vec3 tam_env_haze_warm = vec3(1.00, 0.85, 0.70);
const vec3 tam_env_haze_cool = vec3(0.70, 0.90, 0.95);
const vec3 tam_env_ground_light = vec3(0.40, 0.33, 0.25);
const vec3 tam_env_ground_dark = vec3(0.20, 0.165, 0.125);
const vec3 tam_env_sun_colour = vec3(1.00, 0.93, 0.82);

vec3 tam_env_safe_normalize(vec3 v) {
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0)) return vec3(0.0, 1.0, 0.0);
    vec3 s = v / m;
    return s / sqrt(dot(s, s));
}

vec3 tam_env_haze(vec3 d) { return mix(tam_env_haze_cool, tam_env_haze_warm, 0.5 + 0.5 * d.x); }

float tam_env_soft_square_wave(float x, float width) {
    float sign_ = mod(floor(x), 2.0) == 0.0 ? 1.0 : -1.0;
    float to_edge = abs(x - round(x));
    return sign_ * min(1.0, to_edge / width);
}

vec3 tam_env_ground(vec3 d) {
    float down = -d.y;
    vec3 colour = 0.5 * (tam_env_ground_light + tam_env_ground_dark);
    if (down > 0.1) {
        float distance_ = 1.0 / down;
        float contrast = 1.0 - smoothstep(2.5, 6.0, distance_);
        if (contrast > 0.0) {
            float px = d.x / down, pz = d.z / down;
            float width = 0.02 + 0.01 * distance_ * distance_;
            float checker = tam_env_soft_square_wave(px, width) * tam_env_soft_square_wave(pz, width);
            colour = mix(tam_env_ground_dark, tam_env_ground_light, 0.5 + 0.5 * contrast * checker);
        }
    }
    return mix(colour, tam_env_haze(d), 0.35 * (1.0 - smoothstep(0.0, 0.25, max(down, 0.0))));
}

vec3 tam_env_add_beacons(vec3 d, vec3 sky) {
    float height = 1.0 - smoothstep(0.17, 0.23, d.y);
    if (height <= 0.0) return sky;
    const vec2 axes[4] = vec2[4](vec2(1.0, 0.0), vec2(0.0, 1.0), vec2(-1.0, 0.0), vec2(0.0, -1.0));
    const vec3 colours[4] = vec3[4](vec3(0.85, 0.10, 0.08), vec3(0.10, 0.65, 0.12),
                                    vec3(0.75, 0.10, 0.75), vec3(0.90, 0.75, 0.10));
    for (int i = 0; i < 4; ++i) {
        float along = d.x * axes[i].x + d.z * axes[i].y;
        float across = abs(d.x * axes[i].y - d.z * axes[i].x);
        // atan(0, 0) is undefined in GLSL; C++ atan2 gives 0 there, and so must we.
        float azimuth = (across == 0.0 && along == 0.0) ? 0.0 : atan(across, along);
        float weight = height * (1.0 - smoothstep(0.08, 0.13, azimuth));
        sky = mix(sky, colours[i], 0.85 * weight);
    }
    return sky;
}

// sun_direction need not be unit length; sun_angular_radius in radians (≤ 0: no sun).
vec3 tam_environment(vec3 direction, vec3 sun_direction, float sun_angular_radius, float sun_radiance) {
    vec3 d = tam_env_safe_normalize(direction);
    float up = max(d.y, 0.0);
    float to_zenith = 1.0 - (1.0 - up) * (1.0 - up);
    vec3 sky = tam_env_add_beacons(d, mix(tam_env_haze(d), tam_env_zenith_blue, to_zenith));
    if (sun_angular_radius > 0.0 && sun_radiance > 0.0) {
        vec3 s = tam_env_safe_normalize(sun_direction);
        float a = atan(length(cross(d, s)), dot(d, s));
        float r = sun_angular_radius;
        float disc = 1.0 - smoothstep(0.9 * r, 1.1 * r, a);
        float glow = 0.03 * exp(-(a * a) / (9.0 * r * r)) + 0.008 * exp(-a / 0.35);
        sky += tam_env_sun_colour * (sun_radiance * (disc + glow));
    }
    return mix(tam_env_ground(d), sky, smoothstep(-0.01, 0.01, d.y));
}
