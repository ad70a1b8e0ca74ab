<!-- test and benchmark helpers (built with the tests, not installed): not part of the product's plugins -->
<library path="lib/libconvoy_tracking_test_nodelets">
  <class name="convoy_tracking/TestImagePublisherNodelet" type="convoy_tracking::TestImagePublisherNodelet" base_class_type="nodelet::Nodelet">
    <description>Test helper: publishes synthetic rgba8 target images and the address of each message's pixels.</description>
  </class>
</library>
