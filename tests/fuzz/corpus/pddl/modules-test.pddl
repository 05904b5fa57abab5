;; Peg Solitaire domain

(define (domain pegsolitaire-temporal)
    (:requirements :typing :durative-actions :modules)
    (:types location - object)
    (:modules (checkTrue ?dummy - location
    	      		 conditionchecker checkTrue@libtestModule.so)
              (count ?target - location (stepped-on ?target) 
                         effect countIt@libtestModule.so)
	 )
    (:predicates
        (IN-LINE ?x ?y ?z - location)
        (occupied ?l - location)
        (free ?l - location)
    )
    (:functions
        (stepped-on ?target - location) - number)

    (:durative-action jump
     :parameters (?from - location ?over - location ?to - location)
     :duration (= ?duration 1)
     :condition (and
                    (at start ([checkTrue ?to]))
                    (over all (IN-LINE ?from ?over ?to))
                    (at start (occupied ?from))
                    (at start (occupied ?over))
                    (at start (free ?to))
                )
     :effect (and
                 (at end ([count ?to]))
                 (at start (not (occupied ?from)))
                 (at start (not (occupied ?over)))
                 (at start (not (free ?to)))
                 (at end (free ?from))
                 (at end (free ?over))
                 (at end (occupied ?to))
             )
    )

)

;;@@PROBLEM@@
;; * * o * o 

;; 
;; Target position = 5
;; 
(define (problem pegsolitaire-temporal-000)
    (:domain pegsolitaire-temporal)
    (:objects
        PoS-1 - Location
        pos-2 - Location
        pos-3 - Location
        pos-4 - Location
        pos-5 - Location
    )
    (:init
        (IN-LINE PoS-1 pos-2 pos-3)
        (IN-LINE pos-2 pos-3 pos-4)
        (IN-LINE pos-3 pos-4 pos-5)
        (IN-LINE pos-3 pos-2 PoS-1)
        (IN-LINE pos-4 pos-3 pos-2)
        (IN-LINE pos-5 pos-4 pos-3)
        (free pos-3)
        (free pos-5)
        (occupied PoS-1)
        (occupied pos-2)
        (occupied pos-4)
        (= (stepped-on PoS-1) 0)
        (= (stepped-on pos-2) 0)
        (= (stepped-on pos-3) 0)
        (= (stepped-on pos-4) 0)
        (= (stepped-on pos-5) 0)
    )
    (:goal (and
        (free PoS-1)
        (free pos-2)
        (free pos-3)
        (free pos-4)
        (occupied pos-5)
           )
    )
    (:metric minimize (total-time))
)
