;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
;;; Cost test
;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;

(define (domain costtest)
  (:requirements :strips :typing :durative-actions :numeric-fluents :modules)

  (:types 
   car 
   location
  )

  (:modules
    (costDrive ?target ?goal - location cost 
      costDrive@libtestModule.so)
  )

  (:predicates 
      (at ?c - car ?x - location)
  )

  (:functions
  )

  (:durative-action drive
	     :parameters (?x ?y - location ?c - car)
        :duration (= ?duration [costDrive ?x ?y])
	     :condition (and (at start (at ?c ?x)) (at start (not (= ?x ?y))))
	     :effect
	     (and 
         (at start (not (at ?c ?x)))
         (at end (at ?c ?y)))
  )

)


;;@@PROBLEM@@
(define (problem p)
  (:domain costtest)
;  (:moduleoptions (trajectoryModuleInit@libps_trajectoryModule.so -s telemax_table.dcscene))
  (:objects car1 - car l1 l2 l3 - location)
  (:init 
      (at car1 l1)
  )
  (:goal (and (at car1 l3) ))
)

