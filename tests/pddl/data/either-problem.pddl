; Optimal cost 2: park the car and the bike at s2 (the boat is not a vehicle to park).
(define (problem garage-1)
  (:domain garage)
  (:objects c1 - car k1 - bike y1 - boat s1 s2 - spot)
  (:init (parked c1 s1) (parked k1 s1) (moored y1 s1))
  (:goal (and (parked c1 s2) (parked k1 s2))))
