//! YAML `type:` names mapped to component constructors.
//!
//! Each registered type has a settings struct, deserialized from the component's `options:` with
//! `deny_unknown_fields`, and a constructor from settings to component. An unknown type or option
//! gets a "did you mean".

use crate::component::{AutoDiff, Discipline, ExplicitComponent, ImplicitComponent};
use crate::error::suggest;
use schemars::JsonSchema;
use serde::de::DeserializeOwned;
use std::collections::BTreeMap;

type Constructor = std::sync::Arc<
    dyn Fn(&serde_json::Value, usize) -> Result<Box<dyn Discipline>, BuildError> + Send + Sync,
>;

/// Why a registered type could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BuildError {
    /// No such type.
    #[error("unknown component type `{name}`")]
    UnknownType {
        /// As written.
        name: String,
        /// Close registered names.
        suggestions: Vec<String>,
    },
    /// The options do not deserialize.
    #[error("{message}")]
    Options {
        /// Dotted path inside `options`.
        path: String,
        /// serde's message.
        message: String,
    },
    /// The component rejected its options or failed its setup.
    #[error("{0}")]
    Setup(String),
}

/// One registered type.
#[derive(Clone)]
pub struct RegistryEntry {
    /// The YAML `type:` name.
    pub name: String,
    /// One-line description.
    pub description: String,
    /// JSON Schema of its options.
    pub options_schema: serde_json::Value,
    constructor: Constructor,
}

impl std::fmt::Debug for RegistryEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RegistryEntry")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

/// The table of component types (cheap to clone: constructors are shared).
#[derive(Clone, Debug, Default)]
pub struct Registry {
    entries: BTreeMap<String, RegistryEntry>,
}

fn parse_options<O: DeserializeOwned>(options: &serde_json::Value) -> Result<O, BuildError> {
    let value = if options.is_null() {
        serde_json::Value::Object(Default::default())
    } else {
        options.clone()
    };
    serde_path_to_error::deserialize(value).map_err(|e| {
        let p = e.path().to_string();
        BuildError::Options {
            path: if p == "." { String::new() } else { p },
            message: e.inner().to_string(),
        }
    })
}

impl Registry {
    /// An empty registry.
    pub fn new() -> Self {
        Self::default()
    }

    fn insert(&mut self, name: &str, description: &str, schema: serde_json::Value, c: Constructor) {
        self.entries.insert(
            name.to_string(),
            RegistryEntry {
                name: name.to_string(),
                description: description.to_string(),
                options_schema: schema,
                constructor: c,
            },
        );
    }

    /// Registers an explicit component type built from settings `O`.
    pub fn register_explicit<O, C>(
        &mut self,
        name: &str,
        description: &str,
        make: fn(O) -> Result<C, String>,
    ) where
        O: DeserializeOwned + JsonSchema + 'static,
        C: ExplicitComponent,
    {
        self.register_with::<O, C>(name, description, make, |c, nodes| {
            Ok(Box::new(AutoDiff::explicit_on(c, nodes)?))
        });
    }

    /// Registers an implicit component type built from settings `O`.
    pub fn register_implicit<O, C>(
        &mut self,
        name: &str,
        description: &str,
        make: fn(O) -> Result<C, String>,
    ) where
        O: DeserializeOwned + JsonSchema + 'static,
        C: ImplicitComponent,
    {
        self.register_with::<O, C>(name, description, make, |c, nodes| {
            Ok(Box::new(AutoDiff::implicit_on(c, nodes)?))
        });
    }

    /// Registers a type whose constructor builds the erased discipline itself, for a component
    /// that needs more than the blanket adapter (e.g. a [`crate::component::Staged`]
    /// linearization), from settings `O` and the node count.
    pub fn register_discipline<O>(
        &mut self,
        name: &str,
        description: &str,
        make: fn(O, usize) -> Result<Box<dyn Discipline>, String>,
    ) where
        O: DeserializeOwned + JsonSchema + 'static,
    {
        let schema = serde_json::to_value(schemars::schema_for!(O)).unwrap_or_default();
        let c: Constructor = std::sync::Arc::new(move |options, nodes| {
            let settings = parse_options::<O>(options)?;
            make(settings, nodes).map_err(BuildError::Setup)
        });
        self.insert(name, description, schema, c);
    }

    fn register_with<O, C>(
        &mut self,
        name: &str,
        description: &str,
        make: fn(O) -> Result<C, String>,
        adapt: fn(C, usize) -> Result<Box<dyn Discipline>, String>,
    ) where
        O: DeserializeOwned + JsonSchema + 'static,
        C: 'static,
    {
        let schema = serde_json::to_value(schemars::schema_for!(O)).unwrap_or_default();
        let c: Constructor = std::sync::Arc::new(move |options, nodes| {
            let settings = parse_options::<O>(options)?;
            let component = make(settings).map_err(BuildError::Setup)?;
            adapt(component, nodes).map_err(BuildError::Setup)
        });
        self.insert(name, description, schema, c);
    }

    /// Builds a discipline of type `name` from its options (outside any phase).
    pub fn build(
        &self,
        name: &str,
        options: &serde_json::Value,
    ) -> Result<Box<dyn Discipline>, BuildError> {
        self.build_on(name, options, 1)
    }

    /// Builds a discipline vectorized over `nodes` time nodes.
    pub fn build_on(
        &self,
        name: &str,
        options: &serde_json::Value,
        nodes: usize,
    ) -> Result<Box<dyn Discipline>, BuildError> {
        match self.entries.get(name) {
            Some(e) => (e.constructor)(options, nodes),
            None => Err(BuildError::UnknownType {
                name: name.to_string(),
                suggestions: suggest(name, self.entries.keys().map(String::as_str)),
            }),
        }
    }

    /// Every registered entry, by name.
    pub fn entries(&self) -> impl Iterator<Item = &RegistryEntry> {
        self.entries.values()
    }

    /// Whether `name` is registered.
    pub fn contains(&self, name: &str) -> bool {
        self.entries.contains_key(name)
    }
}
