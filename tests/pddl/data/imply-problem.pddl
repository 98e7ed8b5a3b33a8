; Optimal cost 3: wrap i1, wrap i2, pack b1 (i3 is in the other box).
(define (problem packing-1)
  (:domain packing)
  (:objects i1 i2 i3 - item b1 b2 - box)
  (:init (in i1 b1) (in i2 b1) (in i3 b2))
  (:goal (packed b1)))
