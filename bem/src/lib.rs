//! Scratch crate holding the blade-element momentum module [`bem`].

pub mod bem;
