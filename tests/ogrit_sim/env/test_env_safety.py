import numpy as np

from ogrit_sim.env.safety import collides, time_to_collision

CAR = (4.5, 1.8)


def _row(x, y, h, v):
    return np.array([x, y, h, v, *CAR])


def test_collision_of_oriented_boxes():
    ego = _row(0, 0, 0, 0)
    others = np.stack([_row(4.0, 1.0, 0.5, 0), _row(0, 2.0, 0, 0), _row(3, -3.1, np.pi / 2, 0),
                       _row(3, -3.3, np.pi / 2, 0)])
    # overlapping; side by side 0.2 m apart; corner touching by 0.05 m; 0.15 m apart
    assert collides(ego, others).tolist() == [True, False, True, False]


def test_time_to_collision_head_on_and_crossing():
    ego = _row(0, 0, 0, 10)
    radius = np.hypot(4.5 / 6, 0.9)
    head_on = _row(30, 0, np.pi, 5)  # closing at 15 m/s; front discs 27 m apart
    crossing = _row(20, -20, np.pi / 2, 10)  # meets the ego's path at the same time
    parallel = _row(0, 3.0, 0, 10)
    follower = _row(-8, 0, 0, 15)  # behind, same way: the follower's business
    ttc = time_to_collision(ego, np.stack([head_on, crossing, parallel, follower]))
    assert abs(ttc[0] - (27 - 2 * radius) / 15) < 1e-9
    assert 1.5 < ttc[1] < 2.0
    assert np.isinf(ttc[2]) and np.isinf(ttc[3])
    assert time_to_collision(ego, _row(1, 0.5, 0, 0)[None])[0] == 0.0  # already overlapping
