//! Zero-contour extraction (work in progress on the shapes branch).
