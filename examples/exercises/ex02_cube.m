% Exercise 2: animate a rotating cube.
% A function draws the edges of a cube centred at the origin, moved by a homogeneous
% transform; the rotations about x, and about all axes, are drawn as snapshots.
plotvol([-1.5 1.5 -1.5 1.5 -1.5 1.5]);
hold on
P0 = cube(eye(4));                        % the cube at the origin
title('rotation about x')
for theta = linspace(0, pi/2, 4)
  Px = cube(trotx(theta));
end
figure
plotvol([-1.5 1.5 -1.5 1.5 -1.5 1.5]);
hold on
title('rotation about all axes')
for theta = linspace(0, pi/2, 4)
  Pall = cube(rpy2tr(theta, theta, theta));
end
hold off

function Q = cube(T)
  % The 8 vertices of a unit cube about the origin, transformed by T, and its 12 edges.
  P = [0 1 1 0 0 1 1 0; 0 0 1 1 0 0 1 1; 0 0 0 0 1 1 1 1] - 0.5;
  if nargin < 1
    T = eye(4);
  end
  Q = homtrans(T, P);
  E = [1 2; 2 3; 3 4; 4 1; 5 6; 6 7; 7 8; 8 5; 1 5; 2 6; 3 7; 4 8];
  for k = 1:size(E, 1)
    e = E(k, :);
    line(Q(1, e), Q(2, e), Q(3, e));
  end
end
