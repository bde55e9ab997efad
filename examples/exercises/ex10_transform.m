% Exercise 10: a 3D homogeneous transform.
T = transl(1, 2, 3) * rpy2tr(0.1, 0.2, 0.3)
tranimate(T);
p = T * [1; 2; 3; 1]          % a point transformed, homogeneous
A = inv(T) * T
B = T * inv(T)
