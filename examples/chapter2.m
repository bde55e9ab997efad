% A tour of chapter 2 of Robotics, Vision and Control: Representing Position and Orientation.
% Run it with:  cargo run --release -- run examples/chapter2.m
% Figures are written as SVG into ./pose-plots (choose another with --plot-dir DIR).

disp('--- 2.1.1 Orientation in 2D: rotation matrices (Eq. 2.2)')
R = rot2(0.2)
det(R*R)
syms theta
R = rot2(theta)
simplify(R*R)
simplify(det(R))

disp('--- 2.1.1.2 The matrix exponential')
R = rot2(0.3);
S = logm(R)
vex(S)
expm(S)

disp('--- 2.1.2 Pose in 2D: homogeneous transforms (Eq. 2.11)')
T1 = transl2(1, 2) * trot2(30, 'deg')
plotvol([0 5 0 5]);
trplot2(T1, 'frame', '1', 'color', 'b')
T2 = transl2(2, 1);
trplot2(T2, 'frame', '2', 'color', 'r');
T3 = T1*T2
trplot2(T3, 'frame', '3', 'color', 'g');
T4 = T2*T1;
trplot2(T4, 'frame', '4', 'color', 'c');
P = [3 ; 2];
plot_point(P, 'label', 'P', 'solid', 'ko');
P1 = h2e( inv(T1) * e2h(P) )

disp('--- 2.1.2.2 Rotating about a point, and 2.1.2.3 twists in 2D')
C = [1 2]';
RC = transl2(C) * trot2(2) * transl2(-C)
tw = Twist('R', C)
tw.T(2)
tw.pole'
tw = Twist(transl2(2, 3) * trot2(0.5))

disp('--- 2.2.1 Orientation in 3D')
R = rotx(pi/2) * roty(pi/2)
trplot(R, 'frame', 'A', 'rgb')
R = eul2r(0.1, 0.2, 0.3);
gamma = tr2eul(R)
tr2eul(eul2r(0.1, -0.2, 0.3))
R = rpy2r(0.1, 0.2, 0.3);
gamma = tr2rpy(R)
% Fig. 2.14: the interactive page (open it in a browser; drag the view to orbit).
tripleangle('rpy', [0.1 0.2 0.3])
[theta, v] = tr2angvec(R)
fprintf('a rotation of %.4f rad about [%g %g %g]\n', theta, v)
[x, e] = eig(R);
angle(e(1,1))

disp('--- 2.2.1.6 Exponential coordinates and 2.2.1.7 unit quaternions')
[th, w] = trlog(rotx(0.3))
q = UnitQuaternion( rpy2tr(0.1, 0.2, 0.3) )
q = q * q;
inv(q)
q/q
q*[1 0 0]'
q.plot('frame', 'q');

disp('--- 2.2.2 Pose in 3D')
T = transl(1, 0, 0) * trotx(pi/2) * transl(0, 1, 0)
transl(T)'
trplot(T, 'frame', 'T', 'color', 'r');

disp('--- 2.2.2.3 Twists: a screw motion')
X = transl(3, 4, -4);
angles = [0:0.3:15];
tw = Twist('R', [0 0 1], [2 3 2], 0.5);
tranimate( @(theta) tw.T(theta) * X, angles, ...
    'length', 0.5, 'retain', 'rgb', 'notext');
L = tw.line
L.plot('k:', 'LineWidth', 2)
tw = Twist(transl(1, 2, 3) * eul2tr(0.3, 0.4, 0.5))
fprintf('theta %.4f, pitch %.4f\n', tw.theta, tw.pitch)

disp('--- 2.3.1 Normalization')
R = eye(3,3);
for i=1:100
    R = R * rpy2r(0.2, 0.3, 0.4);
end
det(R) - 1
R = trnorm(R);
det(R) - 1

disp('--- 2.4 The objects')
T1 = SE2(1, 2, 30, 'deg');
about T1
inv(T1) * P
tw = Twist('R', [1 0 0], [0 0 0]);
t2 = tw * tw
tr2angvec(t2.T)
