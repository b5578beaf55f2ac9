//! Hierarchical models (docs/lessons.md §5–§6): a tree of parts, each with the matrix that
//! places it in its parent (`parent_from_node`), walked depth first with a matrix stack —
//! push, multiply, draw, pop — exactly as the classic `glPushMatrix` code does.

use glam::Mat4;

/// One node: a named part placed in its parent's frame.
#[derive(Clone, Debug)]
pub struct Node {
    pub name: String,
    /// Symbolic name of the local matrix, e.g. `T_lu·R_lu`.
    pub local_name: String,
    pub parent_from_node: Mat4,
    /// Whether the node draws a shape (a pure grouping node does not).
    pub draws: bool,
    pub children: Vec<Node>,
}

impl Node {
    pub fn new(
        name: impl Into<String>,
        local_name: impl Into<String>,
        parent_from_node: Mat4,
    ) -> Self {
        Self {
            name: name.into(),
            local_name: local_name.into(),
            parent_from_node,
            draws: true,
            children: Vec::new(),
        }
    }

    pub fn with_child(mut self, child: Node) -> Self {
        self.children.push(child);
        self
    }

    /// Depth-first, parents first: each node with its depth and its world matrix.
    pub fn flatten(&self) -> Vec<(usize, &Node, Mat4)> {
        let mut out = Vec::new();
        fn walk<'a>(
            node: &'a Node,
            depth: usize,
            world_from_parent: Mat4,
            out: &mut Vec<(usize, &'a Node, Mat4)>,
        ) {
            let world = world_from_parent * node.parent_from_node;
            out.push((depth, node, world));
            for child in &node.children {
                walk(child, depth + 1, world, out);
            }
        }
        walk(self, 0, Mat4::IDENTITY, &mut out);
        out
    }

    /// The world matrix of the node called `name`.
    pub fn world_of(&self, name: &str) -> Option<Mat4> {
        self.flatten()
            .into_iter()
            .find(|(_, n, _)| n.name == name)
            .map(|(_, _, m)| m)
    }
}

/// One step of the traversal.
#[derive(Clone, Debug, PartialEq)]
pub enum StackOp {
    /// `glPushMatrix`: keep a copy of the current matrix.
    Push,
    /// `glMultMatrix`: current = current · local.
    Multiply { node: String, local_name: String },
    /// Draw the node's shape with the current matrix.
    Draw { node: String },
    /// `glPopMatrix`: back to the kept copy.
    Pop,
}

/// One traversal step with the stack after it (bottom first) and the current matrix.
#[derive(Clone, Debug)]
pub struct StackState {
    pub op: StackOp,
    /// The saved matrices (bottom first), by the product names they hold.
    pub saved: Vec<(String, Mat4)>,
    pub current_name: String,
    pub current: Mat4,
}

/// Walks the tree the way the lecture's code does: at each node multiply by its local
/// matrix and draw, and around each child push before and pop after.
pub fn traversal(root: &Node) -> Vec<StackState> {
    let mut states = Vec::new();
    let mut saved: Vec<(String, Mat4)> = Vec::new();
    let mut current = ("I".to_owned(), Mat4::IDENTITY);
    fn name_product(current: &str, local: &str) -> String {
        if current == "I" {
            local.to_owned()
        } else {
            format!("{current}·{local}")
        }
    }
    fn visit(
        node: &Node,
        saved: &mut Vec<(String, Mat4)>,
        current: &mut (String, Mat4),
        states: &mut Vec<StackState>,
    ) {
        let record = |op: StackOp,
                      saved: &Vec<(String, Mat4)>,
                      current: &(String, Mat4),
                      states: &mut Vec<StackState>| {
            states.push(StackState {
                op,
                saved: saved.clone(),
                current_name: current.0.clone(),
                current: current.1,
            });
        };
        *current = (
            name_product(&current.0, &node.local_name),
            current.1 * node.parent_from_node,
        );
        record(
            StackOp::Multiply {
                node: node.name.clone(),
                local_name: node.local_name.clone(),
            },
            saved,
            current,
            states,
        );
        if node.draws {
            record(
                StackOp::Draw {
                    node: node.name.clone(),
                },
                saved,
                current,
                states,
            );
        }
        for child in &node.children {
            saved.push(current.clone());
            record(StackOp::Push, saved, current, states);
            visit(child, saved, current, states);
            if let Some(top) = saved.pop() {
                *current = top;
            }
            record(StackOp::Pop, saved, current, states);
        }
    }
    visit(root, &mut saved, &mut current, &mut states);
    states
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn robot() -> Node {
        let t = |y: f32| Mat4::from_translation(Vec3::new(0.0, y, 0.0));
        Node::new("base", "R_b", Mat4::from_rotation_y(0.3)).with_child(
            Node::new("lower", "T_lu·R_lu", t(2.0) * Mat4::from_rotation_z(0.4)).with_child(
                Node::new("upper", "T_uu·R_uu", t(5.0) * Mat4::from_rotation_z(-0.7)),
            ),
        )
    }

    #[test]
    fn world_matrices_are_the_products_down_the_tree() {
        let tree = robot();
        let flat = tree.flatten();
        assert_eq!(flat.len(), 3);
        let expected_upper = Mat4::from_rotation_y(0.3)
            * Mat4::from_translation(Vec3::new(0.0, 2.0, 0.0))
            * Mat4::from_rotation_z(0.4)
            * Mat4::from_translation(Vec3::new(0.0, 5.0, 0.0))
            * Mat4::from_rotation_z(-0.7);
        assert!(tree
            .world_of("upper")
            .is_some_and(|m| m.abs_diff_eq(expected_upper, 1e-6)));
        assert_eq!(flat[2].0, 2);
    }

    #[test]
    fn the_traversal_pushes_and_pops_in_pairs_and_draws_with_the_world_matrices() {
        let tree = Node::new("car", "M_car", Mat4::from_translation(Vec3::X))
            .with_child(Node::new("chassis", "M_c", Mat4::IDENTITY))
            .with_child(Node::new("wheel", "M_w", Mat4::from_translation(Vec3::Z)));
        let states = traversal(&tree);
        let pushes = states.iter().filter(|s| s.op == StackOp::Push).count();
        let pops = states.iter().filter(|s| s.op == StackOp::Pop).count();
        assert_eq!((pushes, pops), (2, 2));
        assert!(states.last().is_some_and(|s| s.saved.is_empty()));
        for state in &states {
            if let StackOp::Draw { node } = &state.op {
                assert!(
                    tree.world_of(node)
                        .is_some_and(|m| m.abs_diff_eq(state.current, 1e-6)),
                    "{node}"
                );
            }
        }
        let wheel = states
            .iter()
            .find(|s| {
                s.op == StackOp::Draw {
                    node: "wheel".into(),
                }
            })
            .expect("drawn");
        assert_eq!(wheel.current_name, "M_car·M_w");
        assert_eq!(wheel.saved.len(), 1);
    }
}
