; Two cubes on a table; cube2 blocks grasping cube1 (a learned block fact). cube1 must go
; to the shelf: cube2 has to be moved aside first. Optimal: pick cube2, place cube2 (aside
; on the same table), pick cube1, move_base, place cube1 = 5.
(define (problem tiago-blocked)
  (:domain tiago)
  (:objects cube1 cube2 shelf table - object
            gripper - arm
            base_shelf base_table - base_pos
            pos_cube1 pos_cube2 aside place_shelf - arm_pos)
  (:init (arm_at up_pos) (free gripper) (base_at base_table)
         (base_path base_shelf base_table) (base_path base_table base_shelf)
         (base_close_to shelf base_shelf) (base_close_to table base_table)
         (graspable cube1) (attached_to cube1 table) (obj_at cube1 pos_cube1)
         (graspable cube2) (attached_to cube2 table) (obj_at cube2 pos_cube2)
         (block cube2 cube1 pos_cube2 pos_cube1)
         (free_pos table aside) (free_pos shelf place_shelf))
  (:goal (attached_to cube1 shelf)))
