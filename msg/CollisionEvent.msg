# A contact between a simulated robot's footprint and an obstacle (or another robot).
# Published by simulator_node on `collisions`, once per contact.
Header header                  # stamp: sim time of the contact; frame_id: the map frame
string robot                   # which robot
string obstacle                # what was hit (obstacle or robot name)
geometry_msgs/Point position   # contact point on the obstacle [m], map frame
float64 closing_speed          # robot's speed toward the contact [m/s]
bool robot_at_fault            # closing_speed > the fault speed (0.05 m/s by default)
