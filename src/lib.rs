//! cosine-astar: step-wise grid path planners for teaching UAV path planning.
#![warn(missing_docs)]
