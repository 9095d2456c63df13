import sys, itertools, dataclasses, numpy as np
import sim_check.planner as P
from sim_check.experiment import placement, _probs
from sim_check.analysis import visual_analysis
from sim_check.hands import get_hand
from sim_check.scene import TrialRenderer, TrialScene, trial_camera
from gtd.objects import OBJECTS
kp = float(sys.argv[4]) if len(sys.argv) > 4 else 1.0
seed = int(sys.argv[1]); values = [float(v) for v in sys.argv[2].split(",")]; hand_name = sys.argv[3] if len(sys.argv) > 3 else "shadow"
held = {v: 0 for v in values}; strict = {v: 0 for v in values}; n = 0
for obj in ("tomato_soup_can", "apple", "orange", "chips_can", "banana"):
    xy, yaw = placement(seed, obj, 0)
    scene = TrialScene(get_hand(hand_name), OBJECTS[obj], xy=xy, yaw=yaw, camera=trial_camera())
    m = scene.model
    for a in range(m.nu):
        if m.actuator(a).name.startswith('hand/robot0:A_'):
            m.actuator_gainprm[a, 0] = kp; m.actuator_biasprm[a, 1] = -kp
    r = TrialRenderer(scene); scene.reset(); frame = r.render(); r.close()
    probs, th = _probs(frame, scene, None)
    om = visual_analysis(frame["image"], probs, count=1, mode="fast", thresholds=th)[0][0]
    x, y, w, h = om.roi
    region = np.zeros(probs.shape[1:], bool); region[y:y+h, x:x+w] = probs[om.grasp_index, y:y+h, x:x+w] >= 0.5
    pre = scene.hand.preshape(om.grasp_type)
    base, pivot = P.pregrasp(frame["depth"], om.point, om.grasp_type, scene.camera, offset=pre.offset, shift=pre.shift, region=region)
    top = P.region_top(frame["depth"], region, scene.camera)
    f = P.TableFilter(scene)
    base, pivot = P.clear_pregrasp(scene, base, pivot, top=top, gap=f.gap)
    hand0 = scene.hand
    for g in itertools.islice((g for g in P.local_search_candidates(base, pivot, rng=np.random.default_rng(0)) if f(g)), 3):
        n += 1; line = []
        for v in values:
            scene.hand = dataclasses.replace(hand0, squeeze=v)
            a = P.execute(scene, g)
            held[v] += a.success; strict[v] += a.strict
            line.append(f"{v}:{a.cause}:{a.moved*1000:.0f}mm/{np.degrees(a.turned):.0f}deg")
        scene.hand = hand0
        print(obj, " ".join(line), flush=True)
print("n", n, "held", held, "strict", strict)
