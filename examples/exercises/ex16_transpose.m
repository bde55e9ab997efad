% Exercise 16: is the inverse of a homogeneous transform its transpose?
T = transl(1, 2, 3) * trotx(0.3);
D = inv(T) - T'
nT = norm(D)                  % not zero: no, unless there is no translation
R = trotx(0.3);
nR = norm(inv(R) - R')        % a pure rotation: yes
