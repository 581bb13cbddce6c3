//! `Imported::origins`: each tree and node of the `.bt` text points back at
//! the element (or hook attribute) it was written for, nested nodes and
//! labels included.

const XML: &str = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence name="both">
      <Fallback>
        <IsOpen/>
        <Open _onHalted="stopped := true"/>
      </Fallback>
      <SubTree ID="Leave"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Leave">
    <Inverter><Walk/></Inverter>
  </BehaviorTree>
</root>"#;

/// The line and column of the element whose text `needle` starts in `bt`.
fn origin_of(imported: &bt_xml::Imported, needle: &str) -> (u32, u32) {
    let at = imported
        .bt
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} in {}", imported.bt));
    let o = imported.origin(at + needle.len() / 2).unwrap();
    (o.line, o.column)
}

#[test]
fn every_node_points_at_its_element() {
    let imported = bt_xml::import(XML).unwrap();
    assert_eq!(origin_of(&imported, "pub tree Main"), (2, 3));
    assert_eq!(origin_of(&imported, "\"both\": sequence"), (3, 5));
    assert_eq!(origin_of(&imported, "fallback {"), (4, 7));
    assert_eq!(origin_of(&imported, "ctx.is_open()"), (5, 9));
    assert_eq!(origin_of(&imported, "#[on_halted("), (6, 15));
    assert_eq!(origin_of(&imported, "action(ctx.open())"), (6, 9));
    assert_eq!(origin_of(&imported, "subtree(Leave"), (8, 7));
    assert_eq!(origin_of(&imported, "pub tree Leave"), (11, 3));
    assert_eq!(origin_of(&imported, "inverter"), (12, 5));
    assert_eq!(origin_of(&imported, "ctx.walk()"), (12, 15));
    // In order of their offsets, before the first tree none.
    let offsets: Vec<usize> = imported.origins.iter().map(|o| o.offset).collect();
    assert!(offsets.is_sorted());
    assert_eq!(imported.origins.len(), 2 + 7 + 1);
    assert_eq!(imported.origin(0), None);
}
