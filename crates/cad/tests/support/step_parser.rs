//! A minimal reader of ISO 10303-21 clear text, written for the tests from the standard's
//! grammar (no code shared with the crate's writer): entity instances `#n=NAME(params);`
//! and complex instances `#n=(A(..)B(..));`, parameters being strings, reals, integers,
//! enumerations, references, `$`, `*`, typed values and nested lists.

use std::collections::BTreeMap;

#[derive(Clone, Debug, PartialEq)]
pub enum Param {
    Str(String),
    Num(f64),
    Enum(String),
    Ref(usize),
    Unset,
    Derived,
    List(Vec<Param>),
    Typed(String, Vec<Param>),
}

/// An instance: its entity name (the first for a complex one) and parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Instance {
    pub name: String,
    pub params: Vec<Param>,
    pub complex: bool,
}

pub struct File {
    pub instances: BTreeMap<usize, Instance>,
    pub header: String,
}

struct P<'a> {
    s: &'a [u8],
    i: usize,
}

impl P<'_> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> u8 {
        self.ws();
        *self.s.get(self.i).unwrap_or(&0)
    }
    fn eat(&mut self, c: u8) {
        assert_eq!(self.peek() as char, c as char, "at byte {}", self.i);
        self.i += 1;
    }
    fn word(&mut self) -> String {
        self.ws();
        let start = self.i;
        while self.i < self.s.len()
            && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
        {
            self.i += 1;
        }
        String::from_utf8(self.s[start..self.i].to_vec()).unwrap()
    }
    fn list(&mut self) -> Vec<Param> {
        self.eat(b'(');
        let mut out = Vec::new();
        if self.peek() == b')' {
            self.i += 1;
            return out;
        }
        loop {
            out.push(self.param());
            match self.peek() {
                b',' => self.i += 1,
                b')' => {
                    self.i += 1;
                    return out;
                }
                c => panic!("unexpected `{}` at byte {}", c as char, self.i),
            }
        }
    }
    fn param(&mut self) -> Param {
        match self.peek() {
            b'\'' => {
                self.i += 1;
                let mut s = String::new();
                loop {
                    let c = self.s[self.i];
                    self.i += 1;
                    if c == b'\'' {
                        if self.s.get(self.i) == Some(&b'\'') {
                            s.push('\'');
                            self.i += 1;
                        } else {
                            return Param::Str(s);
                        }
                    } else {
                        s.push(c as char);
                    }
                }
            }
            b'#' => {
                self.i += 1;
                Param::Ref(self.word().parse().unwrap())
            }
            b'$' => {
                self.i += 1;
                Param::Unset
            }
            b'*' => {
                self.i += 1;
                Param::Derived
            }
            b'.' => {
                self.i += 1;
                let w = self.word();
                self.eat(b'.');
                Param::Enum(w)
            }
            b'(' => Param::List(self.list()),
            c if c == b'-' || c == b'+' || c.is_ascii_digit() => {
                let start = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_digit() || b"+-.E".contains(&self.s[self.i]))
                {
                    self.i += 1;
                }
                let t = std::str::from_utf8(&self.s[start..self.i]).unwrap();
                // Part 21 reals have a decimal point and an upper-case E.
                assert!(!t.contains('e'), "real {t}");
                Param::Num(t.parse().unwrap_or_else(|_| panic!("real {t}")))
            }
            _ => {
                let w = self.word();
                Param::Typed(w, self.list())
            }
        }
    }
}

/// Parses a file; panics (failing the test) on anything it does not understand.
pub fn parse(text: &str) -> File {
    assert!(text.starts_with("ISO-10303-21;"), "no Part 21 start");
    assert!(
        text.trim_end().ends_with("END-ISO-10303-21;"),
        "no Part 21 end"
    );
    let data_at = text.find("\nDATA;").expect("a DATA section");
    let header = text[..data_at].to_string();
    let data = &text[data_at + 6..text.rfind("ENDSEC;").unwrap()];
    let mut instances = BTreeMap::new();
    for stmt in data.split(";\n").map(str::trim).filter(|s| !s.is_empty()) {
        let (id, body) = stmt.split_once('=').expect("#n=...");
        let id: usize = id.trim().trim_start_matches('#').parse().unwrap();
        let mut p = P {
            s: body.as_bytes(),
            i: 0,
        };
        let inst = if p.peek() == b'(' {
            p.i += 1;
            let name = p.word();
            let params = p.list();
            Instance {
                name,
                params,
                complex: true,
            }
        } else {
            let name = p.word();
            let params = p.list();
            Instance {
                name,
                params,
                complex: false,
            }
        };
        assert!(instances.insert(id, inst).is_none(), "#{id} twice");
    }
    File { instances, header }
}

impl File {
    /// Every reference in every instance points at an instance.
    pub fn check_references(&self) {
        fn walk(p: &Param, f: &File) {
            match p {
                Param::Ref(r) => assert!(f.instances.contains_key(r), "#{r} missing"),
                Param::List(l) | Param::Typed(_, l) => l.iter().for_each(|q| walk(q, f)),
                _ => {}
            }
        }
        for i in self.instances.values() {
            i.params.iter().for_each(|p| walk(p, self));
        }
    }

    pub fn of(&self, name: &str) -> impl Iterator<Item = (usize, &Instance)> {
        self.instances
            .iter()
            .filter(move |(_, i)| i.name == name)
            .map(|(k, v)| (*k, v))
    }
}
