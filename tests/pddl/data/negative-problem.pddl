; Optimal cost 3: paint a, dry, paint b.
(define (problem painting-2)
  (:domain painting)
  (:objects a b)
  (:init)
  (:goal (and (painted a) (painted b))))
