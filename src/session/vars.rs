//! The session's variables: each value shared behind a reference count, so that the copy
//! taken before every statement (an error restores it: nothing a user typed is lost) costs a
//! pointer per variable, not a copy of a million-point matrix.

use super::value::Value;
use std::collections::BTreeMap;
use std::rc::Rc;

/// Variables by name.
#[derive(Clone, Debug, Default)]
pub struct Vars(BTreeMap<String, Rc<Value>>);

fn unshare(v: Rc<Value>) -> Value {
    Rc::try_unwrap(v).unwrap_or_else(|v| (*v).clone())
}

impl Vars {
    /// No variables.
    pub fn new() -> Vars {
        Vars::default()
    }

    /// The value of `name`.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.0.get(name).map(|v| &**v)
    }

    /// Whether `name` is defined.
    pub fn contains_key(&self, name: &str) -> bool {
        self.0.contains_key(name)
    }

    /// Sets `name`, returning its previous value.
    pub fn insert(&mut self, name: String, v: Value) -> Option<Value> {
        self.0.insert(name, Rc::new(v)).map(unshare)
    }

    /// Removes `name`, returning its value.
    pub fn remove(&mut self, name: &str) -> Option<Value> {
        self.0.remove(name).map(unshare)
    }

    /// Removes every variable.
    pub fn clear(&mut self) {
        self.0.clear();
    }
}

impl From<BTreeMap<String, Value>> for Vars {
    fn from(m: BTreeMap<String, Value>) -> Vars {
        Vars(m.into_iter().map(|(k, v)| (k, Rc::new(v))).collect())
    }
}

impl std::ops::Index<&String> for Vars {
    type Output = Value;
    fn index(&self, name: &String) -> &Value {
        self.get(name).expect("a defined variable")
    }
}
