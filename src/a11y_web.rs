//! The accessibility mirror for the browser. eframe does not hand egui's accessibility tree
//! to the page, so a screen reader sees only a canvas. This egui plugin copies the tree egui
//! builds every frame (AccessKit) into hidden DOM elements laid over the widgets they stand
//! for — one per widget, with its ARIA role, name, value and state — and turns what a screen
//! reader does to them (click, Enter, Space, arrows, typing) back into AccessKit action
//! requests that egui's widgets already obey.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use egui::accesskit::{Action, ActionData, ActionRequest, Node, NodeId, Role, Toggled, TreeId};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The id of the element that holds the mirror.
pub const ROOT_ID: &str = "lousa-a11y";

/// What the page asked the widgets to do, waiting for the next frame.
type Pending = Arc<Mutex<Vec<ActionRequest>>>;

/// The plugin: takes the tree out of each frame's output and puts requests into the input.
pub struct Mirror {
    pending: Pending,
}

impl Mirror {
    /// Installs the mirror on `ctx`; it turns on egui's accessibility tree from the second
    /// frame on.
    pub fn install(ctx: &egui::Context) {
        ctx.add_plugin(Self {
            pending: Arc::default(),
        });
    }
}

impl egui::Plugin for Mirror {
    fn debug_name(&self) -> &'static str {
        "lousa accessibility mirror"
    }

    fn input_hook(&mut self, ctx: &egui::Context, input: &mut egui::RawInput) {
        // The tree is built from the second frame on: not in any pass of the first (the
        // page's first picture), which the first frame's `output_hook` skips.
        if ctx.cumulative_frame_nr() > 0 {
            ctx.enable_accesskit();
        }
        let Ok(mut pending) = self.pending.lock() else {
            return;
        };
        input
            .events
            .extend(pending.drain(..).map(egui::Event::AccessKitActionRequest));
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        // Not in the first frame (in none of its passes: a discarded sizing pass and the one
        // that paints): the page's first picture waits neither for egui to build the tree nor
        // for a DOM element per widget. The next frame (asked for here) has the tree, and
        // mirrors all of it.
        if ctx.cumulative_frame_nr() == 0 {
            ctx.request_repaint();
            return;
        }
        let Some(update) = output.platform_output.accesskit_update.as_ref() else {
            return;
        };
        let nodes: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        let root = update
            .tree
            .as_ref()
            .map_or_else(|| update.focus, |tree| tree.root);
        let scale = f64::from(ctx.zoom_factor());
        DOM.with(|dom| {
            let mut dom = dom.borrow_mut();
            if dom.is_none() {
                *dom = Dom::create(ctx.clone(), Arc::clone(&self.pending));
            }
            if let Some(dom) = dom.as_mut() {
                dom.sync(&nodes, root, update.focus, scale);
            }
        });
    }
}

thread_local! {
    static DOM: RefCell<Option<Dom>> = const { RefCell::new(None) };
}

/// One mirrored widget.
struct Element {
    node: web_sys::HtmlElement,
    role: Role,
    /// What was last written, so that unchanged attributes are not touched.
    written: HashMap<&'static str, String>,
    children: Vec<NodeId>,
    // The listeners live as long as the element.
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

/// The mirror's elements.
struct Dom {
    document: web_sys::Document,
    root: web_sys::HtmlElement,
    elements: HashMap<NodeId, Element>,
    root_children: Vec<NodeId>,
    ctx: egui::Context,
    pending: Pending,
}

impl Dom {
    fn create(ctx: egui::Context, pending: Pending) -> Option<Self> {
        let document = web_sys::window()?.document()?;
        let root: web_sys::HtmlElement = if let Some(existing) = document.get_element_by_id(ROOT_ID)
        {
            existing.dyn_into().ok()?
        } else {
            let root: web_sys::HtmlElement =
                document.create_element("div").ok()?.dyn_into().ok()?;
            root.set_id(ROOT_ID);
            document.body()?.append_child(&root).ok()?;
            root
        };
        let style = root.style();
        for (k, v) in [
            ("position", "fixed"),
            ("left", "0"),
            ("top", "0"),
            ("width", "0"),
            ("height", "0"),
            ("overflow", "visible"),
            ("pointer-events", "none"),
            ("opacity", "0"),
            ("z-index", "1"),
        ] {
            let _ = style.set_property(k, v);
        }
        let _ = root.set_attribute("role", "application");
        let _ = root.set_attribute("aria-label", "Lousa");
        Some(Self {
            document,
            root,
            elements: HashMap::new(),
            root_children: Vec::new(),
            ctx,
            pending,
        })
    }

    /// Brings the elements in line with this frame's tree.
    fn sync(&mut self, nodes: &HashMap<NodeId, &Node>, root: NodeId, focus: NodeId, scale: f64) {
        // The canvas may not start at the page's corner.
        let canvas_origin = self
            .document
            .query_selector("canvas")
            .ok()
            .flatten()
            .map(|c| c.get_bounding_client_rect())
            .map_or((0.0, 0.0), |r| (r.left(), r.top()));
        let mut seen = std::collections::HashSet::new();
        let mut order = Vec::new();
        visit(nodes, root, None, &mut |id, depth, parent| {
            if depth > 0 {
                order.push((id, parent));
            }
        });
        // The labels of a matrix's grid (anywhere below its table node) are its cells.
        let mut in_tables = std::collections::HashSet::new();
        for (id, _) in &order {
            if nodes.get(id).is_some_and(|n| n.role() == Role::Table) {
                visit(nodes, *id, None, &mut |below, depth, _| {
                    if depth > 0 {
                        in_tables.insert(below);
                    }
                });
            }
        }
        for (id, _) in &order {
            if let Some(node) = nodes.get(id) {
                let in_table = in_tables.contains(id);
                let role = match node.role() {
                    Role::Label if in_table => Role::Cell,
                    role => role,
                };
                if mirrored(role) {
                    let name = accessible_name(nodes, node);
                    self.update_element(*id, node, role, name, scale, canvas_origin);
                    seen.insert(*id);
                }
            }
        }
        // Gone from the tree: gone from the page.
        let gone: Vec<NodeId> = self
            .elements
            .keys()
            .filter(|id| !seen.contains(id))
            .copied()
            .collect();
        for id in gone {
            if let Some(element) = self.elements.remove(&id) {
                element.node.remove();
            }
        }
        // Each element under its nearest mirrored ancestor, in the tree's order.
        self.place_children(nodes, root, None);
        if let Some(element) = self.elements.get(&focus) {
            let active = self.document.active_element();
            let canvas_has_focus = active.as_ref().is_some_and(|a| a.tag_name() == "CANVAS");
            // Follow egui's focus only while the page's focus is already in the mirror.
            if !canvas_has_focus && active.is_some_and(|a| self.root.contains(Some(&a))) {
                let _ = element.node.focus();
            }
        }
    }

    /// Appends each mirrored node's element to the element of its nearest mirrored ancestor
    /// (the root for none), in order, touching the DOM only where the order changed.
    fn place_children(
        &mut self,
        nodes: &HashMap<NodeId, &Node>,
        id: NodeId,
        parent: Option<NodeId>,
    ) {
        let Some(node) = nodes.get(&id) else {
            return;
        };
        let mut mirrored_children = Vec::new();
        collect_mirrored(nodes, node, &mut mirrored_children);
        let container: web_sys::HtmlElement = match parent {
            None => self.root.clone(),
            Some(p) => match self.elements.get(&p) {
                Some(e) => e.node.clone(),
                None => return,
            },
        };
        let unchanged = match parent {
            None => self.root_children == mirrored_children,
            Some(p) => self
                .elements
                .get(&p)
                .is_some_and(|e| e.children == mirrored_children),
        };
        if !unchanged {
            for child in &mirrored_children {
                if let Some(e) = self.elements.get(child) {
                    let _ = container.append_child(&e.node);
                }
            }
            match parent {
                None => self.root_children.clone_from(&mirrored_children),
                Some(p) => {
                    if let Some(e) = self.elements.get_mut(&p) {
                        e.children.clone_from(&mirrored_children);
                    }
                }
            }
        }
        for child in mirrored_children {
            self.place_children(nodes, child, Some(child));
        }
    }

    fn update_element(
        &mut self,
        id: NodeId,
        node: &Node,
        role: Role,
        name: Option<String>,
        scale: f64,
        origin: (f64, f64),
    ) {
        if self.elements.get(&id).is_some_and(|e| e.role != role) {
            if let Some(old) = self.elements.remove(&id) {
                old.node.remove();
            }
        }
        if !self.elements.contains_key(&id) {
            let Some(element) = self.new_element(id, role) else {
                return;
            };
            self.elements.insert(id, element);
        }
        let Some(element) = self.elements.get_mut(&id) else {
            return;
        };
        let attrs = aria_attributes(node, role, name.clone());
        for (key, value) in attrs {
            let old = element.written.get(key);
            match value {
                Some(v) if old != Some(&v) => {
                    let _ = element.node.set_attribute(key, &v);
                    element.written.insert(key, v);
                }
                None if old.is_some() => {
                    let _ = element.node.remove_attribute(key);
                    element.written.remove(key);
                }
                _ => {}
            }
        }
        // Text a screen reader reads in browse mode, and a text field's value.
        let text = if matches!(role, Role::TextInput | Role::MultilineTextInput) {
            node.value().unwrap_or_default().to_owned()
        } else if matches!(role, Role::Label | Role::Cell) {
            name.unwrap_or_default()
        } else {
            String::new()
        };
        if element.written.get("#text") != Some(&text) {
            if let Some(input) = element.node.dyn_ref::<web_sys::HtmlInputElement>() {
                input.set_value(&text);
            } else if matches!(role, Role::Label | Role::Cell) {
                element.node.set_text_content(Some(&text));
            }
            element.written.insert("#text", text);
        }
        // Over the widget: a screen reader's highlight lands on it.
        let rect = node.bounds().map(|b| {
            format!(
                "left:{:.1}px;top:{:.1}px;width:{:.1}px;height:{:.1}px",
                origin.0 + b.x0 * scale,
                origin.1 + b.y0 * scale,
                (b.x1 - b.x0).max(0.0) * scale,
                (b.y1 - b.y0).max(0.0) * scale
            )
        });
        let style = format!(
            "position:fixed;{};margin:0;padding:0;border:0;overflow:hidden;",
            rect.unwrap_or_default()
        );
        if element.written.get("style") != Some(&style) {
            let _ = element.node.set_attribute("style", &style);
            element.written.insert("style", style);
        }
    }

    fn new_element(&self, id: NodeId, role: Role) -> Option<Element> {
        let tag = match role {
            Role::TextInput | Role::MultilineTextInput => "input",
            _ => "div",
        };
        let element: web_sys::HtmlElement =
            self.document.create_element(tag).ok()?.dyn_into().ok()?;
        let _ = element.set_attribute("data-lousa-node", &id.0.to_string());
        if actionable(role) {
            let _ = element.set_attribute("tabindex", "-1");
        }
        let mut listeners = Vec::new();
        let request = {
            let pending = Arc::clone(&self.pending);
            let ctx = self.ctx.clone();
            move |action: Action, data: Option<ActionData>| {
                if let Ok(mut pending) = pending.lock() {
                    pending.push(ActionRequest {
                        action,
                        target_tree: TreeId::ROOT,
                        target_node: id,
                        data,
                    });
                }
                ctx.request_repaint();
            }
        };
        if actionable(role) {
            let click = request.clone();
            let on_click =
                Closure::<dyn FnMut(web_sys::Event)>::new(move |_event: web_sys::Event| {
                    click(Action::Click, None);
                });
            let _ = element
                .add_event_listener_with_callback("click", on_click.as_ref().unchecked_ref());
            listeners.push(on_click);
            let key = request.clone();
            let on_key = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
                let Some(event) = event.dyn_ref::<web_sys::KeyboardEvent>() else {
                    return;
                };
                let action = match (role, event.key().as_str()) {
                    (Role::Slider | Role::SpinButton, "ArrowUp" | "ArrowRight") => {
                        Some(Action::Increment)
                    }
                    (Role::Slider | Role::SpinButton, "ArrowDown" | "ArrowLeft") => {
                        Some(Action::Decrement)
                    }
                    (Role::TextInput | Role::MultilineTextInput, _) => None,
                    (_, "Enter" | " ") => Some(Action::Click),
                    _ => None,
                };
                if let Some(action) = action {
                    event.prevent_default();
                    key(action, None);
                }
            });
            let _ = element
                .add_event_listener_with_callback("keydown", on_key.as_ref().unchecked_ref());
            listeners.push(on_key);
            let focus = request.clone();
            let on_focus =
                Closure::<dyn FnMut(web_sys::Event)>::new(move |_event: web_sys::Event| {
                    focus(Action::Focus, None);
                });
            let _ = element
                .add_event_listener_with_callback("focus", on_focus.as_ref().unchecked_ref());
            listeners.push(on_focus);
        }
        if matches!(role, Role::TextInput | Role::MultilineTextInput) {
            let typed = request;
            let on_input =
                Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
                    let value = event
                        .target()
                        .and_then(|t| t.dyn_into::<web_sys::HtmlInputElement>().ok())
                        .map(|i| i.value())
                        .unwrap_or_default();
                    typed(Action::SetValue, Some(ActionData::Value(value.into())));
                });
            let _ = element
                .add_event_listener_with_callback("input", on_input.as_ref().unchecked_ref());
            listeners.push(on_input);
        }
        Some(Element {
            node: element,
            role,
            written: HashMap::new(),
            children: Vec::new(),
            _listeners: listeners,
        })
    }
}

/// What a node is called: its label, or the labels of the nodes that label it (a slider's
/// text), or its value.
fn accessible_name(nodes: &HashMap<NodeId, &Node>, node: &Node) -> Option<String> {
    if let Some(label) = node.label() {
        return Some(label.to_owned());
    }
    let by: Vec<&str> = node
        .labelled_by()
        .iter()
        .filter_map(|id| nodes.get(id))
        .filter_map(|n| n.label().or_else(|| n.value()))
        .collect();
    if by.is_empty() {
        node.value().map(str::to_owned)
    } else {
        Some(by.join(" "))
    }
}

/// The ARIA attributes of a node (None: the attribute is absent).
fn aria_attributes(
    node: &Node,
    role: Role,
    name: Option<String>,
) -> Vec<(&'static str, Option<String>)> {
    let mut attrs: Vec<(&'static str, Option<String>)> = Vec::new();
    attrs.push(("role", aria_role(role).map(str::to_owned)));
    // Static text is read from the element's text; the others are named by aria-label.
    let labelled = !matches!(role, Role::Label | Role::Cell);
    attrs.push(("aria-label", name.filter(|_| labelled)));
    if let Some(description) = node.description() {
        attrs.push(("aria-description", Some(description.to_owned())));
    }
    if let Some(value) = node.numeric_value() {
        attrs.push(("aria-valuenow", Some(format_number(value))));
        attrs.push(("aria-valuemin", node.min_numeric_value().map(format_number)));
        attrs.push(("aria-valuemax", node.max_numeric_value().map(format_number)));
        if let Some(text) = node.value() {
            attrs.push(("aria-valuetext", Some(text.to_owned())));
        }
    }
    if let Some(toggled) = node.toggled() {
        let state = match toggled {
            Toggled::True => "true",
            Toggled::False => "false",
            Toggled::Mixed => "mixed",
        };
        let key = if matches!(role, Role::Button) {
            "aria-pressed"
        } else {
            "aria-checked"
        };
        attrs.push((key, Some(state.to_owned())));
    }
    if let Some(selected) = node.is_selected() {
        attrs.push(("aria-selected", Some(selected.to_string())));
    }
    attrs.push((
        "aria-disabled",
        node.is_disabled().then(|| "true".to_owned()),
    ));
    if let Some(index) = node.row_index() {
        attrs.push(("aria-rowindex", Some((index + 1).to_string())));
    }
    if let Some(index) = node.column_index() {
        attrs.push(("aria-colindex", Some((index + 1).to_string())));
    }
    attrs
}

/// Depth-first over the tree from `id` (depth 0 is the root), with each node's parent.
fn visit(
    nodes: &HashMap<NodeId, &Node>,
    id: NodeId,
    parent: Option<NodeId>,
    f: &mut impl FnMut(NodeId, usize, Option<NodeId>),
) {
    fn go(
        nodes: &HashMap<NodeId, &Node>,
        id: NodeId,
        depth: usize,
        parent: Option<NodeId>,
        f: &mut impl FnMut(NodeId, usize, Option<NodeId>),
    ) {
        if depth > 64 {
            return;
        }
        f(id, depth, parent);
        if let Some(node) = nodes.get(&id) {
            for child in node.children() {
                go(nodes, *child, depth + 1, Some(id), f);
            }
        }
    }
    go(nodes, id, 0, parent, f);
}

/// The nearest mirrored descendants of `node` (looking through unmirrored containers).
fn collect_mirrored(nodes: &HashMap<NodeId, &Node>, node: &Node, out: &mut Vec<NodeId>) {
    for child in node.children() {
        match nodes.get(child) {
            Some(n) if mirrored(n.role()) => out.push(*child),
            Some(n) => collect_mirrored(nodes, n, out),
            None => {}
        }
    }
}

/// Whether a node of this role gets an element (containers and text runs do not).
fn mirrored(role: Role) -> bool {
    aria_role(role).is_some() || matches!(role, Role::Label)
}

/// Whether the page can act on it.
fn actionable(role: Role) -> bool {
    matches!(
        role,
        Role::Button
            | Role::CheckBox
            | Role::RadioButton
            | Role::Slider
            | Role::SpinButton
            | Role::Tab
            | Role::ComboBox
            | Role::Link
            | Role::TextInput
            | Role::MultilineTextInput
            | Role::MenuItem
            | Role::Switch
    )
}

/// The ARIA role of an AccessKit role (None: an element without a role, or none at all).
pub fn aria_role(role: Role) -> Option<&'static str> {
    Some(match role {
        Role::Button => "button",
        Role::CheckBox | Role::Switch => "checkbox",
        Role::RadioButton => "radio",
        Role::Slider => "slider",
        Role::SpinButton => "spinbutton",
        Role::TextInput | Role::MultilineTextInput => "textbox",
        Role::Tab => "tab",
        Role::TabList => "tablist",
        Role::ComboBox => "combobox",
        Role::Link => "link",
        Role::Image => "img",
        Role::Table | Role::Grid => "table",
        Role::Cell | Role::GridCell => "cell",
        Role::Row => "row",
        Role::MenuItem => "menuitem",
        Role::Menu => "menu",
        Role::Window | Role::Dialog => "dialog",
        Role::Heading => "heading",
        Role::ProgressIndicator => "progressbar",
        _ => return None,
    })
}

fn format_number(value: f64) -> String {
    if value.is_finite() {
        let text = format!("{value:.4}");
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        "0".to_owned()
    }
}
