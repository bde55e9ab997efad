% Exercise 18: negative roll, pitch and yaw survive the round trip through a rotation matrix;
% ZYZ Euler angles with a negative theta do not (tr2eul returns theta >= 0).
angles = [0.1 -0.2 0.3; -0.5 0.4 -1.2; -2.5 -1.3 3.0];
rpy_back = zeros(3);
for k = 1:3
  rpy_back(k, :) = tr2rpy(rpy2r(angles(k, :)));
end
rpy_back
eul = [0.1 -0.2 0.3];
eul_back = tr2eul(eul2r(eul))
same = norm(eul2r(eul_back) - eul2r(eul))
