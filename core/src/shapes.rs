//! Shapes (work in progress on the shapes branch).
