<library path="lib/libpioneer_tracking_nodelets">
  <class name="pioneer_tracking/TrackerNodelet" type="pioneer_tracking::TrackerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The linear-algebra trajectory tracker (same class as tracker_node).</description>
  </class>
</library>
