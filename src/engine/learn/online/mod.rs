//! Online goal babbling: learning from every movement as it is made, with a local linear map or
//! the polynomial.

pub mod exploration_walk;
pub mod goal_selection;
pub mod local_linear_map;
pub mod online_learner;
pub mod online_marks;
pub mod online_model;
pub mod online_state;
