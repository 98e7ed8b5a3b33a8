; SPDX-License-Identifier: Apache-2.0
(define (problem two-ways) (:domain roads)
  (:objects a b g trap - place)
  (:init (road home a) (road a b) (road b g) (road home trap) (road trap g)
         (trap trap) (goal-place g))
  (:goal (and (done) (safe))))
