"""innerspeech as a ROS node: the message mapping (messages), the ROS 1 transport, the node."""
