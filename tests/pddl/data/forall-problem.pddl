; Optimal cost 3: switch on r2 and r3, then finish.
(define (problem lights-3)
  (:domain lights)
  (:objects r1 r2 r3 - room)
  (:init (lit r1))
  (:goal (done)))
