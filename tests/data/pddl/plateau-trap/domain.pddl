; A plateau that stalls the portfolio's first search under its default budgets, in well under a
; second (tests/planner/symbolic/test_plateau_restart.cpp, tests/app/test_plan_command.cpp).
;
; `shortcut` leads into a trap: there `finish` looks one `set-a` away, but (a) and (b) exclude
; each other (set-a deletes b, set-b deletes a), so the goal is out of reach. The delete
; relaxation does not see that dead end (every atom stays reachable), so FF reports none, the
; first search keeps the goal count and the pair dead-end check never arms. With the lamps, which
; can be switched at will, the trap holds 2^(lamps+1) states at one FF value: the lazy first search
; explores it until it stalls (kDefaultRestartStallExpansions without a better FF value). The way
; to the goal is `advance` along the stages and `arrive`, longer than the shortcut's relaxed plan.
; Moves cost more than the rest, so on a problem with the :metric the portfolio's restart is the
; eager plateau restart; without it every action costs the same.
(define (domain plateau-trap)
  (:requirements :strips :typing :negative-preconditions :action-costs)
  (:types lamp stage)
  (:predicates (start) (half) (a) (b) (goal-reached) (on ?l - lamp)
               (at-stage ?s - stage) (next ?s ?t - stage) (last ?s - stage))
  (:functions (total-cost))
  (:action switch-on :parameters (?l - lamp)
    :precondition (not (on ?l))
    :effect (and (on ?l) (increase (total-cost) 1)))
  (:action switch-off :parameters (?l - lamp)
    :precondition (on ?l)
    :effect (and (not (on ?l)) (increase (total-cost) 1)))
  (:action shortcut
    :precondition (start)
    :effect (and (half) (b) (not (start)) (increase (total-cost) 1)))
  (:action set-a
    :precondition (b)
    :effect (and (a) (not (b)) (increase (total-cost) 1)))
  (:action set-b
    :precondition (a)
    :effect (and (b) (not (a)) (increase (total-cost) 1)))
  (:action finish
    :precondition (and (half) (a) (b))
    :effect (and (goal-reached) (increase (total-cost) 1)))
  (:action advance :parameters (?s ?t - stage)
    :precondition (and (start) (at-stage ?s) (next ?s ?t))
    :effect (and (at-stage ?t) (not (at-stage ?s)) (increase (total-cost) 2)))
  (:action arrive :parameters (?s - stage)
    :precondition (and (at-stage ?s) (last ?s))
    :effect (and (goal-reached) (increase (total-cost) 2))))
