; Optimal cost 7: drive a c (3), drive c b (4); the direct road costs 10, flying 20.
(define (problem roads-1)
  (:domain roads)
  (:objects a b c - city)
  (:init (at a) (road a b) (road a c) (road c b)
         (= (distance a b) 10) (= (distance a c) 3) (= (distance c b) 4)
         (= (total-cost) 0))
  (:goal (at b))
  (:metric minimize (total-cost)))
