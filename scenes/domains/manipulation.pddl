; The manipulation domain of Dornhege et al., "Integrating Symbolic and Geometric Planning for
; Mobile Manipulation" (§II), in PDDL/M as Attaché's planner reads it.
;
; Differences from the paper's excerpt (see docs/integrated.md):
;  * the excerpt declares the grasp parameter as ?q but uses ?g; here it is ?g throughout;
;  * places are of type `place` (the excerpt's `static`): a named spot on a static object, as in
;    the scene files, so several objects can stand on one table;
;  * `(graspable ?x ?g)` is a static fact listing the grasps a scene defines for each object, so
;    grounding never builds pick-ups with grasps the object does not have;
;  * the put-down module pair, which the excerpt only mentions, mirrors the pick-up pair;
;  * `(lifted_from ?x ?y)`: an object is not put straight back where it was just lifted from.
;    That step only undoes the pick-up (the arm returns home after every put-down, so the state
;    is the one before it), and ruling it out saves the search a motion query per pick-up.
;
; State the modules read through the callbacks: the arm configuration (q0)..(q6) [rad], every
; movable's pose (p0 ?o)..(p11 ?o) — the first three rows of its 4x4 world transform X_WO,
; row-major: p0 p1 p2 = R row 0, p3 = x, p4 p5 p6 = R row 1, p7 = y, p8 p9 p10 = R row 2, p11 = z —
; and the predicates `on` / `holding`. The module library (planner/modules/) finds the scene file,
; seed, safety distance and planning budget in the problem's :moduleoptions.

(define (domain manipulation)
  (:requirements :strips :typing :durative-actions :numeric-fluents :modules)
  (:types movable place grasp)
  (:predicates
    (on ?x - movable ?y - place)
    (holding ?x - movable ?g - grasp)
    (graspable ?x - movable ?g - grasp)
    (handempty)
    (arm_moving)
    (lifted_from ?x - movable ?y - place))
  (:functions
    (q0) (q1) (q2) (q3) (q4) (q5) (q6)
    (p0 ?o - movable) (p1 ?o - movable) (p2 ?o - movable) (p3 ?o - movable)
    (p4 ?o - movable) (p5 ?o - movable) (p6 ?o - movable) (p7 ?o - movable)
    (p8 ?o - movable) (p9 ?o - movable) (p10 ?o - movable) (p11 ?o - movable))
  (:modules
    (checkTransit ?target - movable ?place - place ?grasp - grasp
      conditionchecker checkTransit@libattache_manipulation.so)
    (applyTransit ?target - movable ?place - place ?grasp - grasp
      (q0) (q1) (q2) (q3) (q4) (q5) (q6)
      (p0 ?target) (p1 ?target) (p2 ?target) (p3 ?target)
      (p4 ?target) (p5 ?target) (p6 ?target) (p7 ?target)
      (p8 ?target) (p9 ?target) (p10 ?target) (p11 ?target)
      effect applyTransit@libattache_manipulation.so)
    (checkTransfer ?target - movable ?place - place ?grasp - grasp
      conditionchecker checkTransfer@libattache_manipulation.so)
    (applyTransfer ?target - movable ?place - place ?grasp - grasp
      (q0) (q1) (q2) (q3) (q4) (q5) (q6)
      (p0 ?target) (p1 ?target) (p2 ?target) (p3 ?target)
      (p4 ?target) (p5 ?target) (p6 ?target) (p7 ?target)
      (p8 ?target) (p9 ?target) (p10 ?target) (p11 ?target)
      effect applyTransfer@libattache_manipulation.so))

  ; Transit path: move the empty hand to ?x at ?y and grasp it with ?g.
  (:durative-action pick-up
    :parameters (?x - movable ?y - place ?g - grasp)
    :duration (= ?duration 1)
    :condition (and
      (at start (not (arm_moving)))
      (at start (on ?x ?y))
      (at start (handempty))
      (at start (graspable ?x ?g))
      (at start ([checkTransit ?x ?y ?g])))
    :effect (and
      (at start (arm_moving))
      (at end (not (arm_moving)))
      (at end (not (on ?x ?y)))
      (at end (not (handempty)))
      (at end (holding ?x ?g))
      (at end (lifted_from ?x ?y))
      (at end ([applyTransit ?x ?y ?g]))))

  ; Transfer path: carry the held ?x to ?y and release it there.
  (:durative-action put-down
    :parameters (?x - movable ?y - place ?g - grasp)
    :duration (= ?duration 1)
    :condition (and
      (at start (not (arm_moving)))
      (at start (holding ?x ?g))
      (at start (not (lifted_from ?x ?y)))
      (at start ([checkTransfer ?x ?y ?g])))
    :effect (and
      (at start (arm_moving))
      (at end (not (arm_moving)))
      (at end (on ?x ?y))
      (at end (handempty))
      (at end (not (holding ?x ?g)))
      (at end (forall (?z - place) (not (lifted_from ?x ?z))))
      (at end ([applyTransfer ?x ?y ?g])))))
