//! The model graph (petgraph) and the execution sequence from its strongly connected components.

use super::ModelCore;
use petgraph::algo::tarjan_scc;
use petgraph::graph::{DiGraph, NodeIndex};
use serde::Serialize;

/// One step of the execution sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ExecutionStep {
    /// Run one component.
    Component(usize),
    /// Solve coupled block `k`.
    Block(usize),
}

/// The graph of data flow between components: an edge `a → b` when `b` reads an output of `a`.
pub fn data_graph(core: &ModelCore) -> DiGraph<usize, Vec<String>> {
    let mut g: DiGraph<usize, Vec<String>> = DiGraph::new();
    let nodes: Vec<NodeIndex> = (0..core.slots.len()).map(|c| g.add_node(c)).collect();
    for (c, slot) in core.slots.iter().enumerate() {
        for link in &slot.links {
            let src = &core.sources[link.source];
            if let Some(owner) = src.owner {
                match g.find_edge(nodes[owner], nodes[c]) {
                    Some(e) => g[e].push(src.name.clone()),
                    None => {
                        g.add_edge(nodes[owner], nodes[c], vec![src.name.clone()]);
                    }
                }
            }
        }
    }
    g
}

/// The execution sequence and the coupled blocks (each a list of components in declaration
/// order). Blocks come from Tarjan's strongly connected components; a single component that
/// reads its own output is a block too.
pub fn sequence(core: &ModelCore) -> (Vec<ExecutionStep>, Vec<Vec<usize>>) {
    let g = data_graph(core);
    let mut sccs = tarjan_scc(&g);
    sccs.reverse(); // petgraph gives reverse topological order
    let mut steps = Vec::new();
    let mut blocks = Vec::new();
    for scc in sccs {
        let mut members: Vec<usize> = scc.iter().map(|n| g[*n]).collect();
        members.sort_unstable();
        let self_loop = members.len() == 1 && g.find_edge(scc[0], scc[0]).is_some();
        if members.len() > 1 || self_loop {
            steps.push(ExecutionStep::Block(blocks.len()));
            blocks.push(members);
        } else {
            steps.push(ExecutionStep::Component(members[0]));
        }
    }
    (steps, blocks)
}

/// A printable view of the model graph.
#[derive(Clone, Debug, Serialize)]
pub struct GraphView {
    /// Components: name and type.
    pub components: Vec<(String, String)>,
    /// Edges: from, to, the variables carried.
    pub edges: Vec<(String, String, Vec<String>)>,
    /// Coupled blocks, by component names, with their solver.
    pub blocks: Vec<(Vec<String>, String)>,
    /// The execution sequence, by names (a block as `[a, b]`).
    pub sequence: Vec<String>,
}

impl GraphView {
    /// The view of a model.
    pub fn of(model: &super::Model) -> Self {
        let core = &model.core;
        let g = data_graph(core);
        let name = |c: usize| core.slots[c].name.clone();
        let edges = g
            .edge_indices()
            .filter_map(|e| {
                let (a, b) = g.edge_endpoints(e)?;
                Some((name(g[a]), name(g[b]), g[e].clone()))
            })
            .collect();
        let blocks: Vec<(Vec<String>, String)> = model
            .blocks
            .iter()
            .map(|b| {
                (
                    b.members.iter().map(|&m| name(m)).collect(),
                    b.solver.name().to_string(),
                )
            })
            .collect();
        let sequence = model
            .sequence
            .iter()
            .map(|s| match s {
                ExecutionStep::Component(c) => name(*c),
                ExecutionStep::Block(k) => format!("[{}]", blocks[*k].0.join(", ")),
            })
            .collect();
        Self {
            components: core
                .slots
                .iter()
                .map(|s| (s.name.clone(), s.kind.clone()))
                .collect(),
            edges,
            blocks,
            sequence,
        }
    }

    /// Graphviz dot text, coupled blocks as clusters.
    pub fn to_dot(&self) -> String {
        let mut s = String::from("digraph model {\n  rankdir=LR;\n  node [shape=box];\n");
        for (k, (members, solver)) in self.blocks.iter().enumerate() {
            s.push_str(&format!(
                "  subgraph cluster_{k} {{\n    label=\"coupled block {k} ({solver})\";\n"
            ));
            for m in members {
                s.push_str(&format!("    \"{m}\";\n"));
            }
            s.push_str("  }\n");
        }
        for (n, t) in &self.components {
            s.push_str(&format!("  \"{n}\" [label=\"{n}\\n{t}\"];\n"));
        }
        for (a, b, vars) in &self.edges {
            s.push_str(&format!(
                "  \"{a}\" -> \"{b}\" [label=\"{}\"];\n",
                vars.join(", ")
            ));
        }
        s.push_str("}\n");
        s
    }
}
