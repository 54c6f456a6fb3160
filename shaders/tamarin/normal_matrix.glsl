// Normals for shaders that have only the model (or model-view) matrix's upper 3×3 m.
//
// tam_normal_matrix(m) is the cofactor matrix cof(m) = det(m)·m^-T (its columns are the cross
// products of m's columns) times the sign of det(m), scaled so its largest entry is 1:
// parallel to the inverse-transpose with a positive factor, so normals keep their side.
// Normalise the product. tam_transform_normal(m, n) does the whole product as well, and returns
// the unit normal.
//
// Why not transpose(inverse(m)): inverse() divides by det(m). Under a non-uniform scale such as
// (1e-4, 1, 1e4) between rotations, det in float is the small difference of terms ~1e8 times
// larger and comes out with the wrong sign (normals turned inside out) or 0 (NaN); for a
// uniform scale beyond ~1e±13 it leaves float range altogether.
// Why double: each cofactor is a difference of two products of floats. Such a product is exact
// in double (24 + 24 bits ≤ 53), so each cofactor is correctly rounded however much the
// difference cancels, nothing can overflow or underflow (|product| < 2^256), and det's sign is
// right unless m's condition number exceeds ~1e15.
// tam_normal_matrix rounds the cofactors to float, after which a product with a normal that
// the matrix nearly cancels (C·n much shorter than |C|·|n|) loses accuracy in proportion, as
// any float normal matrix does; tam_transform_normal keeps the product in double and rounds
// only the unit result, a few ulp for every normal.
// Double arithmetic is core GLSL 4.00; where it is slow, upload the host's normal_matrix
// semantic (computed in double on the CPU) instead.
//
// A matrix of rank ≤ 1 (or with non-finite entries) has no normal direction left and gives the
// identity, as the host's normal_matrix does; a normal the matrix maps to 0 comes back as 0.

double tam_normal_matrix_max_abs(dvec3 v) { return max(abs(v.x), max(abs(v.y), abs(v.z))); }

// The cofactor matrix with det's sign, largest entry 1, in double.
dmat3 tam_normal_matrix_d(mat3 m) {
    dvec3 a = dvec3(m[0]), b = dvec3(m[1]), c = dvec3(m[2]);
    dvec3 c0 = cross(b, c), c1 = cross(c, a), c2 = cross(a, b);
    double largest = max(tam_normal_matrix_max_abs(c0),
                         max(tam_normal_matrix_max_abs(c1), tam_normal_matrix_max_abs(c2)));
    // Written so that NaN fails too: !(x > 0), and the test for Inf.
    if (!(largest > 0.0) || largest > 1.0e300) return dmat3(1.0);
    double det = dot(a, c0);
    double k = (det < 0.0 ? -1.0 : 1.0) / largest;
    return dmat3(c0 * k, c1 * k, c2 * k);
}

mat3 tam_normal_matrix(mat3 m) { return mat3(tam_normal_matrix_d(m)); }

vec3 tam_transform_normal(mat3 m, vec3 n) {
    dvec3 t = tam_normal_matrix_d(m) * dvec3(n);
    double largest = tam_normal_matrix_max_abs(t);
    if (!(largest > 0.0)) return vec3(0.0);
    t /= largest;
    return vec3(t / sqrt(dot(t, t)));
}
