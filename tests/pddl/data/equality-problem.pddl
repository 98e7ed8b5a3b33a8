; Optimal cost 2: go p1 p2, go p2 p3. Six ground actions (no self-loops).
(define (problem tour-3)
  (:domain tour)
  (:objects p1 p2 p3 - place)
  (:init (at p1) (visited p1))
  (:goal (and (visited p2) (visited p3))))
