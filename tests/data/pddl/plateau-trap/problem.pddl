; 15 lamps, 10 stages: moves cost 2, the rest 1 (:metric).
(define (problem plateau-trap-costs) (:domain plateau-trap)
  (:objects l1 l2 l3 l4 l5 l6 l7 l8 l9 l10 l11 l12 l13 l14 l15 - lamp
            s1 s2 s3 s4 s5 s6 s7 s8 s9 s10 - stage)
  (:init (start) (at-stage s1) (last s10) (= (total-cost) 0)
         (next s1 s2) (next s2 s3) (next s3 s4) (next s4 s5) (next s5 s6) (next s6 s7) (next s7 s8) (next s8 s9) (next s9 s10))
  (:goal (goal-reached))
  (:metric minimize (total-cost)))
