; Fixed task the plan-file fuzz target reads plans against: typed objects, a classical and two
; durative actions, a numeric fluent with a metric, conditional and quantified effects.
(define (domain fuzz-transport)
  (:requirements :strips :typing :durative-actions :numeric-fluents :conditional-effects
                 :universal-preconditions :negative-preconditions)
  (:types vehicle package - object truck - vehicle location)
  (:predicates (at ?o - object ?l - location) (in ?p - package ?v - vehicle) (road ?a ?b - location))
  (:functions (distance ?a ?b - location) (fuel ?v - vehicle) (total-fuel-used))
  (:durative-action drive
    :parameters (?v - truck ?from ?to - location)
    :duration (= ?duration (distance ?from ?to))
    :condition (and (at start (at ?v ?from)) (at start (road ?from ?to))
                    (at start (>= (fuel ?v) (distance ?from ?to))))
    :effect (and (at start (not (at ?v ?from))) (at end (at ?v ?to))
                 (at start (decrease (fuel ?v) (distance ?from ?to)))
                 (at end (increase (total-fuel-used) (distance ?from ?to)))))
  (:durative-action load
    :parameters (?p - package ?v - truck ?l - location)
    :duration (= ?duration 1)
    :condition (and (at start (at ?p ?l)) (over all (at ?v ?l)))
    :effect (and (at start (not (at ?p ?l))) (at end (in ?p ?v))))
  (:action unload
    :parameters (?p - package ?v - truck ?l - location)
    :precondition (and (in ?p ?v) (at ?v ?l) (forall (?q - package) (not (at ?q ?l))))
    :effect (and (not (in ?p ?v)) (at ?p ?l)
                 (forall (?q - package) (when (in ?q ?v) (at ?q ?l))))))
