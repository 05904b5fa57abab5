;; Transport
;;

(define (domain transport)
  (:requirements :typing :durative-actions :numeric-fluents :modules)
  (:types
        location target locatable - object
        vehicle package - locatable
  )
  (:modules
      (can_load ?v - vehicle ?p - package conditionchecker can_load@libtransportModule.so)
;      (subplan_generator genSubplan@libtransportModule.so outputSubplan@libtransportModule.so execSubplan@libtransportModule.so)
  )

  (:predicates 
     (road ?l1 ?l2 - location)
     (at ?x - locatable ?y - location)
     (in ?x - package ?y - vehicle)
     (has-petrol-station ?l - location)
     (ready-loading ?v - vehicle)
  )

  (:functions
     (capacity ?v - vehicle)
     (road-length ?l1 ?l2 - location)
     (package-size ?p - package)
  )

  (:durative-action drive
    :parameters (?v - vehicle ?l1 ?l2 - location)
    :duration (= ?duration (road-length ?l1 ?l2))
    :condition (and
        (at start (at ?v ?l1))
        (at start (road ?l1 ?l2))
      )
    :effect (and
        (at start (not (at ?v ?l1)))
        (at end (at ?v ?l2))
      )
  )

  (:durative-action pick-up
    :parameters (?v - vehicle ?l - location ?p - package)
    :duration (= ?duration 1)
    :condition (and
        (at start (at ?v ?l))
        (over all (at ?v ?l))
        (at start (at ?p ?l))
        (at start (>= (capacity ?v) (package-size ?p)))
        (at start (ready-loading ?v))
        (at start ([can_load ?v ?p]))
      )
    :effect (and
        (at start (not (at ?p ?l)))
        (at end (in ?p ?v))
        (at start (decrease (capacity ?v) (package-size ?p)))
	; lock vehicle
        (at start (not (ready-loading ?v)))
        (at end (ready-loading ?v))
      )
  )

  (:durative-action drop
    :parameters (?v - vehicle ?l - location ?p - package)
    :duration (= ?duration 1)
    :condition (and
        (at start (at ?v ?l))
        (over all (at ?v ?l))
        (at start (in ?p ?v))
        (at start (ready-loading ?v))
      )
    :effect (and
        (at start (not (in ?p ?v)))
        (at end (at ?p ?l))
        (at end (increase (capacity ?v) (package-size ?p)))
        ; lock vehicle
        (at start (not (ready-loading ?v)))
        (at end (ready-loading ?v))
      )
  )

)

;;@@PROBLEM@@
; Transport p01-10-city-5nodes-1000size-3degree-100mindistance-2trucks-2packagespercity-2008seed

(define (problem transport-p01-10-city-5nodes-1000size-3degree-100mindistance-2trucks-2packagespercity-2008seed)
 (:domain transport)
 (:objects
  city-loc-1 - location
  city-loc-2 - location
  city-loc-3 - location
  city-loc-4 - location
  city-loc-5 - location
  truck-1 - vehicle
  truck-2 - vehicle
  package-1 - package
  package-2 - package
 )
 (:init
  ; 748,385 -> 890,543
  (road city-loc-3 city-loc-1)
  (= (road-length city-loc-3 city-loc-1) 22)
  (= (fuel-demand city-loc-3 city-loc-1) 43)
  ; 890,543 -> 748,385
  (road city-loc-1 city-loc-3)
  (= (road-length city-loc-1 city-loc-3) 22)
  (= (fuel-demand city-loc-1 city-loc-3) 43)
  ; 748,385 -> 384,50
  (road city-loc-3 city-loc-2)
  (= (road-length city-loc-3 city-loc-2) 50)
  (= (fuel-demand city-loc-3 city-loc-2) 99)
  ; 384,50 -> 748,385
  (road city-loc-2 city-loc-3)
  (= (road-length city-loc-2 city-loc-3) 50)
  (= (fuel-demand city-loc-2 city-loc-3) 99)
  ; 912,799 -> 890,543
  (road city-loc-4 city-loc-1)
  (= (road-length city-loc-4 city-loc-1) 26)
  (= (fuel-demand city-loc-4 city-loc-1) 52)
  ; 890,543 -> 912,799
  (road city-loc-1 city-loc-4)
  (= (road-length city-loc-1 city-loc-4) 26)
  (= (fuel-demand city-loc-1 city-loc-4) 52)
  ; 912,799 -> 748,385
  (road city-loc-4 city-loc-3)
  (= (road-length city-loc-4 city-loc-3) 45)
  (= (fuel-demand city-loc-4 city-loc-3) 89)
  ; 748,385 -> 912,799
  (road city-loc-3 city-loc-4)
  (= (road-length city-loc-3 city-loc-4) 45)
  (= (fuel-demand city-loc-3 city-loc-4) 89)
  ; 977,899 -> 890,543
  (road city-loc-5 city-loc-1)
  (= (road-length city-loc-5 city-loc-1) 37)
  (= (fuel-demand city-loc-5 city-loc-1) 74)
  ; 890,543 -> 977,899
  (road city-loc-1 city-loc-5)
  (= (road-length city-loc-1 city-loc-5) 37)
  (= (fuel-demand city-loc-1 city-loc-5) 74)
  ; 977,899 -> 912,799
  (road city-loc-5 city-loc-4)
  (= (road-length city-loc-5 city-loc-4) 12)
  (= (fuel-demand city-loc-5 city-loc-4) 24)
  ; 912,799 -> 977,899
  (road city-loc-4 city-loc-5)
  (= (road-length city-loc-4 city-loc-5) 12)
  (= (fuel-demand city-loc-4 city-loc-5) 24)
  (at package-1 city-loc-3)
  (= (package-size package-1) 23)
  (at package-2 city-loc-4)
  (= (package-size package-2) 55)
  (has-petrol-station city-loc-1)
  (at truck-1 city-loc-3)
  (ready-loading truck-1)
  (= (capacity truck-1) 250.0)
  (= (fuel-left truck-1) 424)
  (= (fuel-max truck-1) 424)
  (at truck-2 city-loc-4)
  (ready-loading truck-2)
  (= (capacity truck-2) 250.0)
  (= (fuel-left truck-2) 424)
  (= (fuel-max truck-2) 424)
 )
 (:goal (and
  (at package-1 city-loc-2)
  (at package-2 city-loc-3)
 ))
 (:metric minimize (total-time))
)
